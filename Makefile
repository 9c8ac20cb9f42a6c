# humanoid_skills: one entry point for set-up, build, tests, demo and benchmarks.
# Every target installs what it needs (scripts/setup.sh, idempotent) and builds first.
BUILD ?= build
JOBS ?= 2
GEN := $(BUILD)/devel/lib/humanoid_skills/generate_urdf

.PHONY: all setup build test demo urdf bench train evaluate results clean

all: build

setup:
	bash scripts/setup.sh

build: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo
	cmake --build $(BUILD) -j$(JOBS) -- --no-print-directory

# All tests (gtest and rostest); exits non-zero when any test fails.
test: build
	BUILD=$(BUILD) JOBS=$(JOBS) bash scripts/run_tests.sh

# The main job: a bounded headless run of the simulation; prints env-steps/s and its output paths.
demo: build
	BUILD=$(BUILD) bash scripts/demo.sh

# Train one scenario of config/scenarios/ (RESUME=<run dir> continues a run; OBJECTS=a,b,c: one sim worker per object).
SCENARIO ?= reach_quick
RESUME ?=
OBJECTS ?=
train: build
	bash -c 'source scripts/ros_env.sh && roslaunch humanoid_skills train.launch scenario:=$(SCENARIO) resume:=$(RESUME) objects:=$(OBJECTS)'

# Evaluate a checkpoint: make evaluate SCENARIO=reach_quick (models/reach_quick.pt on the scenario it
# ships with, models/reach_quick.scenario.yaml), or CHECKPOINT=<run>/best.pt on config/scenarios/$(SCENARIO).yaml.
CHECKPOINT ?= models/$(SCENARIO).pt
EVAL_SCENARIO = $(if $(wildcard $(basename $(CHECKPOINT)).scenario.yaml),$(basename $(CHECKPOINT)).scenario.yaml,config/scenarios/$(SCENARIO).yaml)
evaluate: build
	bash -c 'source scripts/ros_env.sh && roslaunch humanoid_skills evaluate.launch scenario_file:=$(abspath $(EVAL_SCENARIO)) checkpoint:=$(abspath $(CHECKPOINT))'

# RESULTS.md: the paper's three tables and the models' rows from the evaluation files in results/.
results:
	/usr/bin/python3 scripts/report results/report.yaml --out results --markdown RESULTS.md

# Regenerate the URDFs and meshes from config/robots/humanoid.yaml and config/objects.yaml.
urdf: build
	$(GEN) config/robots/humanoid.yaml config/objects.yaml urdf

bench: build
	$(BUILD)/bench/sim_throughput
	$(BUILD)/bench/contact_fidelity
	$(BUILD)/bench/features_cost
	BUILD=$(BUILD) bash bench/loop_throughput.sh
	BUILD=$(BUILD) bash bench/loop_cpu.sh
	BUILD=$(BUILD) bash bench/ppo_update.sh
	bench/object_finger_bound.py

clean:
	rm -rf $(BUILD)
