# gouge-cyclic: set-up, build, demo, tests. Everything runs on Debian's /usr/bin/python3 and yade.
PY      := /usr/bin/python3
YADE    := yade
EXT     := $(shell $(PY)-config --extension-suffix 2>/dev/null || echo .so)
NATIVE  := engines/native/porefluid_native$(EXT)
DEBS    := yade python3-yade python3-numpy python3-scipy python3-matplotlib python3-h5py python3-pytest \
           python3-future python3-pybind11 pybind11-dev python3-dev g++ make
PRESET  ?= small

.PHONY: deps build demo test test-fast test-slurm figures bench accuracy stability clean

deps:          ## install what is missing from Debian (needs root or sudo)
	@missing=$$(for p in $(DEBS); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing: $$missing"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

build: deps $(NATIVE)
	@mkdir -p runs/logs   # yade-batch --log needs it (it hangs when the folder is missing)

$(NATIVE): engines/native/porefluid.cpp
	g++ -O3 -Wall -shared -std=c++17 -fPIC $$($(PY) -m pybind11 --includes) $< -o $@.tmp && mv $@.tmp $@   # atomic: running jobs keep theirs

demo: build    ## short real dry cyclic scene at preset small: one HDF5 run file and one PNG
	$(YADE) -n -x yade_scripts/run.py configs/dry_cyclic.toml preset=$(PRESET) forcing.frequency=10 \
	    forcing.cycles=2 output.name=demo_dry output.overwrite=true
	$(PY) figures/fig_demo.py run=runs/demo_dry.h5 out=figures/out/demo_dry.png

test: build
	$(PY) -m pytest -q tests

test-fast:     ## the tests that need neither YADE nor a read-back of every record (pytest -m; tests/conftest.py)
	$(PY) -m pytest -q -m "not yade and not records" tests

figures: build
	$(PY) figures/make_all.py preset=$(PRESET)

bench: build
	$(PY) benchmarks/step_cost.py preset=small steps=20000
	$(PY) benchmarks/step_cost.py preset=paper steps=3000

clean:
	rm -f $(NATIVE)
	rm -rf figures/out benchmarks/out

accuracy: build   ## error against run time (docs/accuracy.md): records results/accuracy/$(PRESET).json
	$(YADE) -n -x yade_scripts/accuracy_study.py preset=$(PRESET)
	$(PY) benchmarks/solver_accuracy.py
	$(PY) figures/fig_accuracy.py preset=$(PRESET)
	$(PY) yade_scripts/update_docs.py

stability: build  ## stiff and extreme cases (docs/stability.md): records results/stability/matrix.json
	$(YADE) -n -x yade_scripts/stability_matrix.py
	$(PY) yade_scripts/update_docs.py

test-slurm: build   ## a real one-node SLURM on this machine: array, requeue, resume (docs/running.md)
	tests/slurm/run.sh
