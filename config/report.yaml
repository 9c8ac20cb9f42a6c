# scripts/report spec: the paper's three tables from this package's evaluation runs.
#   scripts/report config/report.yaml --out output/report
# Paths are relative to this file's directory. A row's `evaluation` is a directory written by
# evaluate.launch (run_dir:=...); `run` is its training run directory (learning-speed columns);
# `paper` names the paper's row it is compared with (config/paper_results.yaml; default: the id);
# `command` is printed when the evaluation does not record its own. Rows not run yet print as
# "not run". The commands that fill a row:
#   roslaunch humanoid_skills train.launch scenario:=S run_dir:=output/runs/S
#   roslaunch humanoid_skills evaluate.launch scenario:=S checkpoint:=output/runs/S/best.pt run_dir:=output/runs/S/eval_best
#   roslaunch humanoid_skills evaluate.launch scenario:=grasp_chwsc6_d1 checkpoint:=output/runs/grasp_chwsc6_d1/best.pt object:=O run_dir:=output/eval/zero_shot_O
title: humanoid_skills against the paper
ablation:
  - {id: "CHWSC(6), D(1)", run: ../output/runs/grasp_chwsc6_d1, evaluation: ../output/runs/grasp_chwsc6_d1/eval_best}
  - {id: "CHWSC(5), D(1)", run: ../output/runs/grasp_chwsc5_d1, evaluation: ../output/runs/grasp_chwsc5_d1/eval_best}
  - {id: "CHWSC(4), D(1)", run: ../output/runs/grasp_chwsc4_d1, evaluation: ../output/runs/grasp_chwsc4_d1/eval_best}
  - {id: "CHWSC(3), D(1)", run: ../output/runs/grasp_chwsc3_d1, evaluation: ../output/runs/grasp_chwsc3_d1/eval_best}
  - {id: "CHWSC(2), D(1)", run: ../output/runs/grasp_chwsc2_d1, evaluation: ../output/runs/grasp_chwsc2_d1/eval_best}
  - {id: "CHWSC(1), D(1)", run: ../output/runs/grasp_chwsc1_d1, evaluation: ../output/runs/grasp_chwsc1_d1/eval_best}
  - {id: "CHWSC(0), D(1)", run: ../output/runs/grasp_chwsc0_d1, evaluation: ../output/runs/grasp_chwsc0_d1/eval_best}
  - {id: "CHWSC(6), D(5)", run: ../output/runs/grasp_chwsc6_d5, evaluation: ../output/runs/grasp_chwsc6_d5/eval_best}
  - {id: "No CHWSC, D(1)", run: ../output/runs/grasp_no_chwsc_d1, evaluation: ../output/runs/grasp_no_chwsc_d1/eval_best}
  - {id: "Unconvoluted, D(1)", run: ../output/runs/grasp_unconvoluted_d1, evaluation: ../output/runs/grasp_unconvoluted_d1/eval_best}
  - {id: "CHWSC(6), No D", run: ../output/runs/grasp_chwsc6_no_d, evaluation: ../output/runs/grasp_chwsc6_no_d/eval_best}
  - {id: "Neither", run: ../output/runs/grasp_neither, evaluation: ../output/runs/grasp_neither/eval_best}
  # The 2-core presets (not the paper's experiments; compared with the nearest paper row).
  - {id: "grasp_hand_quick CHWSC(6)", paper: "CHWSC(6), D(1)", run: ../output/runs/grasp_hand_quick_s6, evaluation: ../output/runs/grasp_hand_quick_s6/eval_final}
  - {id: "grasp_hand_quick none", paper: "No CHWSC, D(1)", run: ../output/runs/grasp_hand_quick_none_s6, evaluation: ../output/runs/grasp_hand_quick_none_s6/eval_final}
zero_shot:
  - {object: sphere, evaluation: ../output/eval/zero_shot_sphere}
  - {object: cuboid, evaluation: ../output/eval/zero_shot_cuboid}
  - {object: cylinder, evaluation: ../output/eval/zero_shot_cylinder}
  - {object: tetrahedron, evaluation: ../output/eval/zero_shot_tetrahedron}
  - {object: octahedron, evaluation: ../output/eval/zero_shot_octahedron}
  - {object: icosahedron, evaluation: ../output/eval/zero_shot_icosahedron}
composition:
  - {variant: full72, evaluation: ../output/eval/composition_full72}
  - {variant: passive32, evaluation: ../output/eval/composition_passive32}
  - {variant: nofingers32, evaluation: ../output/eval/composition_nofingers32}
