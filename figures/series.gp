# Force and slider speed of one study (its first replica): see transition.gp.
load "figures/transition.gp"
