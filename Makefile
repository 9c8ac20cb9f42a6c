# humanoid_skills: one entry point for set-up, build, tests, demo and benchmarks.
# Every target installs what it needs (scripts/setup.sh, idempotent) and builds first.
BUILD ?= build
JOBS ?= 2
GEN := $(BUILD)/devel/lib/humanoid_skills/generate_urdf

.PHONY: all setup build test demo urdf bench train evaluate clean

all: build

setup:
	bash scripts/setup.sh

build: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo
	cmake --build $(BUILD) -j$(JOBS)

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

# Evaluate a checkpoint on its scenario: make evaluate SCENARIO=reach_quick CHECKPOINT=models/reach_quick.pt
CHECKPOINT ?= models/$(SCENARIO).pt
evaluate: build
	bash -c 'source scripts/ros_env.sh && roslaunch humanoid_skills evaluate.launch scenario:=$(SCENARIO) checkpoint:=$(CHECKPOINT)'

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
