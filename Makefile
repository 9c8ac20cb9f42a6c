# humanoid_skills: one entry point for set-up, build, tests, demo and benchmarks.
# Every target installs what it needs (scripts/setup.sh, idempotent) and builds first.
BUILD ?= build
JOBS ?= 2
GEN := $(BUILD)/devel/lib/humanoid_skills/generate_urdf

.PHONY: all setup build test demo urdf bench train evaluate evaluate-composed results clean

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

# Train one scenario of config/scenarios/ (RESUME=<run dir> continues a run; INIT=<checkpoint.pt> starts a new run
# from a model's weights; OBJECTS=a,b,c: one sim worker per object).
SCENARIO ?= reach_quick
RESUME ?=
INIT ?=
OBJECTS ?=
train: build
	bash -c 'source scripts/ros_env.sh && scripts/roslaunch_checked humanoid_skills train.launch scenario:=$(SCENARIO) resume:=$(RESUME) init:=$(INIT) objects:=$(OBJECTS)'

# Evaluate a checkpoint: make evaluate SCENARIO=reach_quick (models/reach_quick.pt on the scenario it
# ships with, models/reach_quick.scenario.yaml), or CHECKPOINT=<run>/best.pt on config/scenarios/$(SCENARIO).yaml.
CHECKPOINT ?= models/$(SCENARIO).pt
EVAL_SCENARIO = $(if $(wildcard $(basename $(CHECKPOINT)).scenario.yaml),$(basename $(CHECKPOINT)).scenario.yaml,config/scenarios/$(SCENARIO).yaml)
# RUN_DIR= chooses the output folder; the target fails unless the evaluation wrote its evaluation.yaml
# (roslaunch exits 0 even when a required node died; scripts/roslaunch_checked fails then too).
EVAL_STAMP := $(shell date +%Y%m%d_%H%M%S)
EVAL_DIR = $(abspath $(or $(RUN_DIR),output/evaluations/$(notdir $(basename $(CHECKPOINT)))_$(EVAL_STAMP)))
evaluate: build
	rm -f $(EVAL_DIR)/evaluation.yaml
	bash -c 'source scripts/ros_env.sh && scripts/roslaunch_checked humanoid_skills evaluate.launch scenario_file:=$(abspath $(EVAL_SCENARIO)) checkpoint:=$(abspath $(CHECKPOINT)) run_dir:=$(EVAL_DIR)'
	@test -f $(EVAL_DIR)/evaluation.yaml || { echo "make evaluate: no $(EVAL_DIR)/evaluation.yaml: a node failed (see the log above)" >&2; exit 1; }
	@echo "make evaluate: $(EVAL_DIR)/evaluation.yaml"

# The composed skill on one variant's stand-up policy: 64 envs, one episode each (3000 steps), the
# grasp policy of models/, writing evaluation.yaml (composition_success_rate and a rate per stage)
# and episodes.csv to RUN_DIR. full72 takes models/standup_full72.pt, else models/standup_quick.pt.
VARIANT ?= full72
COMPOSED_ENVS ?= 64
STANDUP_MODEL = $(firstword $(wildcard models/standup_$(VARIANT).pt) $(if $(filter full72,$(VARIANT)),$(wildcard models/standup_quick.pt)))
COMPOSED_DIR = $(abspath $(or $(RUN_DIR),output/evaluations/composed_$(VARIANT)_$(EVAL_STAMP)))
evaluate-composed: build
	@test -n "$(STANDUP_MODEL)" || { echo "make evaluate-composed: no stand-up model for $(VARIANT) (models/standup_$(VARIANT).pt); train one: make train SCENARIO=standup_$(VARIANT)" >&2; exit 1; }
	rm -f $(COMPOSED_DIR)/evaluation.yaml
	bash -c 'source scripts/ros_env.sh && scripts/roslaunch_checked humanoid_skills pipeline.launch trained:=true num_envs:=$(COMPOSED_ENVS) max_steps:=3001 seed:=1001 output:=log standup_checkpoint:=$(abspath $(STANDUP_MODEL)) evaluate_dir:=$(COMPOSED_DIR)'
	@test -f $(COMPOSED_DIR)/evaluation.yaml || { echo "make evaluate-composed: no evaluation.yaml: a node failed (see ~/.ros/log)" >&2; exit 1; }
	@cat $(COMPOSED_DIR)/evaluation.yaml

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
