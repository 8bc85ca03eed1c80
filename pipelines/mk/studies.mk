# The studies. A study is a set of configs run as R replicas (pack seeds 1..R) and
# analysed together. Per study STUDY:
#   STUDY.dir    its config folder (default configs/STUDY): pack.toml relax.toml shear.toml
#                events.toml shuffle.toml stats.toml spectrum.toml synth.toml (each optional)
#   STUDY.base   another study whose configs this one overlays (see config.mk)
#   STUDY.R      replicas (independent seeds; catalogs pooled by gs-events, one replica id each)
#   STUDY.sim    analyse another study's simulations (a threshold study re-runs gs-events
#                and what follows, never the simulation)
#   STUDY.analysis  folder of the analysis defaults (events shuffle stats spectrum .toml) for
#                stages the study has no file for (default configs/analysis)
#   STUDY.kind   dem (default) | synthetic (catalog from gs-synth with synth.toml)
#   STUDY.label  legend text
#   STUDY.zoom   gs-export options of the zoomed power window of the events figure
# Every study listed in STUDIES gets the stage rules of stages.mk.

# --- small cases ------------------------------------------------------------------------------
# ci: the simulation configs of configs/ci (a 40-disk bed) overlaid by configs/ci-pipeline
# (a longer, faster pull, so that there are events to analyse), analysed with small settings.
ci-sim.dir := configs/ci
ci.dir := configs/ci-pipeline
ci.base := ci-sim
ci.analysis := configs/analysis-ci
ci.R := 2
ci.label := ci

# demo: configs/demo (a 600-disk bed) overlaid by configs/demo-pipeline (40 s at 3 mm/s).
demo-sim.dir := configs/demo
demo.dir := configs/demo-pipeline
demo.base := demo-sim
demo.analysis := configs/analysis-demo
DEMO_R ?= 2
demo.R := $(DEMO_R)
demo.label := demo: 600 disks, c = 3 mm/s
demo.zoom := --t-min 10 --t-max 16

# Analysis pipeline on catalogs with known answers (no simulation): develops and checks the
# figures in seconds.
synthetic.dir := configs/synthetic
synthetic.kind := synthetic
synthetic.R := 4
synthetic.label := synthetic (independent events)
synthetic-etas.dir := configs/synthetic-etas
synthetic-etas.kind := synthetic
synthetic-etas.R := 4
synthetic-etas.label := synthetic ETAS (triggering)

# --- the paper (full size: N = 7770, c = 0.1 mm/s) --------------------------------------------
PAPER_R ?= 8
paper.dir := configs/paper
paper.R := $(PAPER_R)
paper.label := base: c = 0.1 mm/s
paper.zoom := --t-min 200 --t-max 260

# overlay = a paper variant: its folder holds only the keys it changes.
define OVERLAY
$1.dir := configs/$1
$1.base := paper
$1.R := $$(or $3,$$(PAPER_R))
$1.label := $2
endef
# Driving-rate pair (figs. Transition, powerSpectra): 1000 mm/s; short, it slides stably.
$(eval $(call OVERLAY,paper-fast,c = 1000 mm/s,1))
# Inter-particle (substrate) and slider-substrate friction (fig. avlFriction).
$(eval $(call OVERLAY,paper-mu-1-1,{/Symbol m}_t = 1  {/Symbol m}_r = 1 ; slider 1 0))
$(eval $(call OVERLAY,paper-mu-01-01,{/Symbol m}_t = 0.1  {/Symbol m}_r = 0.1 ; slider 1 0))
$(eval $(call OVERLAY,paper-mu-slider-05,{/Symbol m}_t = 10  {/Symbol m}_r = 10 ; slider 0.5 0))
# Damping (fig. avlDamping): eta_n0 and gamma_r halved and doubled together.
$(eval $(call OVERLAY,paper-damp-half,{/Symbol h}_{n0} = 2.5e5  {/Symbol g}_r = 5e3))
$(eval $(call OVERLAY,paper-damp-double,{/Symbol h}_{n0} = 1e6  {/Symbol g}_r = 2e4))
# Polydispersity (fig. Polydis): mono R = 2.5 mm; bi = the base; two uniform species ranges.
$(eval $(call OVERLAY,paper-mono,mono R = 2.5))
$(eval $(call OVERLAY,paper-poly-35-55,poly R = 3.5 ... 5.5 mm))
$(eval $(call OVERLAY,paper-poly-30-70,poly R = 3.0 ... 7.0 mm))
# Groove depth h_r/r_i (figs. Slider, WaitingLaw, crRoughness, SliderProductivity, SliderOmori,
# SliderBath); 1.0 is the base.
$(eval $(call OVERLAY,paper-groove-06,h_r/r_i = 0.6))
$(eval $(call OVERLAY,paper-groove-04,h_r/r_i = 0.4))
$(eval $(call OVERLAY,paper-groove-02,h_r/r_i = 0.2))
# Thresholds: Udot_c (fig. avlThresholds) and S_c analyse the base's simulations.
define THRESHOLD
$(call OVERLAY,$1,$2)
$1.sim := paper
endef
$(eval $(call THRESHOLD,paper-udot-1e-7,Udot_c = 10^{-7} W))
$(eval $(call THRESHOLD,paper-udot-1e-5,Udot_c = 10^{-5} W))
$(eval $(call THRESHOLD,paper-sc-1e-5,S_c = 10^{-5} J))
$(eval $(call THRESHOLD,paper-sc-1e-4,S_c = 10^{-4} J))

PAPER_STUDIES := paper paper-fast paper-mu-1-1 paper-mu-01-01 paper-mu-slider-05 \
  paper-damp-half paper-damp-double paper-mono paper-poly-35-55 paper-poly-30-70 \
  paper-groove-06 paper-groove-04 paper-groove-02 paper-udot-1e-7 paper-udot-1e-5 \
  paper-sc-1e-5 paper-sc-1e-4
# The studies with statistics: the fast case slides steadily (Udot far above any Udot_c, so its
# catalog is empty) and the paper draws only its series and spectrum (figs. Transition,
# powerSpectra b).
PAPER_STAT_STUDIES := $(filter-out paper-fast,$(PAPER_STUDIES))
# Not in the paper, so not in make paper: the base case on a rough floor (a row of frozen
# grains, configs/paper-rough-floor; docs/scene.md "Floor"). make runs/paper-rough-floor/exponents.txt
$(eval $(call OVERLAY,paper-rough-floor,base on a rough floor))
# Not in the paper either: the base's runs at a threshold above our bed's creep floor
# (docs/contact-law.md, "A threshold above the floor"). make study-paper-udot-2e-5
$(eval $(call THRESHOLD,paper-udot-2e-5,Udot_c = 2e-5 W (above our floor)))
STUDIES := ci demo synthetic synthetic-etas $(PAPER_STUDIES) paper-rough-floor paper-udot-2e-5

# Primary size threshold S_c [J] of the scatter tables (gs-export catalog); the S_c studies
# set their own (their stats.toml sets gs-stats' --s-c to match).
paper-sc-1e-5.sc := 1e-5
paper-sc-1e-4.sc := 1e-4
sc = $(or $($1.sc),1e-6)
