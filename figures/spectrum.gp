# Power spectrum of one study's force (first replica): see spectra.gp.
load "figures/spectra.gp"
