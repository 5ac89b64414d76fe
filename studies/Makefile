# The paper's studies (D'Addetta & Ramm 2006, §4.4 and §5.2) as make targets:
# dem-mesh -> dem-microstructure -> dem-solve -> dem-post -> report, one folder
# per run. See docs/studies.md.
#
#   make -C studies                       # quick variant of every study, REPORT in OUT
#   make -C studies -j2 VARIANT=full      # the paper's sizes
#   make -C studies VARIANT=full report   # studies/REPORT.md from the full runs
#   make -C studies RUN="srun -n1 -c1" -j64 VARIANT=full   # hand each tool run to Slurm
#   make -C studies tension_size          # one study
#
# Variables:
#   VARIANT  quick (few particles, short runs; CI) or full (the paper's sizes)
#   SETTINGS default (the scene configs' integrator and adaptive loading) or
#            paper (Gear 6 at 5e-7 s; §5: the settings before issue 20), OUT
#            and the report then get a -paper suffix (docs/time-to-solution.md)
#   STUDIES  which study descriptions (names in descriptions/, without .yaml)
#   OUT      output folder (default: <repo>/out/studies/<VARIANT>, ignored by git)
#   BIN      folder of the four tools (default: <repo>/build/studies/bin)
#   RUN      prefix of every tool run (a batch scheduler's launcher), empty by default
#   PYTHON   interpreter with matplotlib (default /usr/bin/python3)
# The report's curves and measures come from the analysis package python/dem2d
# (docs/python.md); a change there reruns the reports, not the runs.

STUDIES_DIR := $(patsubst %/,%,$(dir $(abspath $(lastword $(MAKEFILE_LIST)))))
ROOT        := $(abspath $(STUDIES_DIR)/..)
VARIANT     ?= quick
SETTINGS    ?= default
SUFFIX      := $(if $(filter paper,$(SETTINGS)),-paper,)
STUDIES     ?= tension_size compression_platens micro_compression micro_tension beams_vs_interfaces
OUT         ?= $(ROOT)/out/studies/$(VARIANT)$(SUFFIX)
BIN         ?= $(ROOT)/build/studies/bin
RUN         ?=
PYTHON      ?= /usr/bin/python3
SCRIPTS     := $(STUDIES_DIR)/scripts
PACKAGE     := $(wildcard $(ROOT)/python/dem2d/*.py)
DESCRIPTIONS := $(foreach s,$(STUDIES),$(STUDIES_DIR)/descriptions/$(s).yaml)

ifeq ($(filter quick full,$(VARIANT)),)
$(error VARIANT must be quick or full, not '$(VARIANT)')
endif
ifeq ($(filter default paper,$(SETTINGS)),)
$(error SETTINGS must be default or paper, not '$(SETTINGS)')
endif

# Generate the configs and the rules now, before make reads the rules: gen.py
# rewrites a file only when its content changes, so the timestamps that make
# compares move only when a step's inputs really changed.
GEN_STATUS := $(shell $(PYTHON) $(SCRIPTS)/gen.py --root $(ROOT) --out $(OUT) --variant $(VARIANT) --settings $(SETTINGS) $(DESCRIPTIONS) >&2; echo $$?)
ifneq ($(GEN_STATUS),0)
$(error gen.py failed on the study descriptions (see the message above))
endif
include $(OUT)/studies.mk

.DEFAULT_GOAL := all
.PHONY: all report clean
all: $(OUT)/REPORT.md

$(OUT)/REPORT.md: $(STUDY_REPORTS) $(SCRIPTS)/report.py
	$(PYTHON) $(SCRIPTS)/report.py assemble $(OUT) $@ $(STUDY_REPORTS)

# The committed report: generated from the runs of VARIANT, figures copied
# into studies/figures/<VARIANT>/.
report: $(STUDY_REPORTS)
	$(PYTHON) $(SCRIPTS)/report.py assemble $(OUT) $(STUDIES_DIR)/REPORT$(SUFFIX).md $(STUDY_REPORTS) --figures $(STUDIES_DIR)/figures/$(VARIANT)$(SUFFIX)

clean:
	rm -rf $(OUT)

# A failed tool run leaves no half-made target behind.
.DELETE_ON_ERROR:
