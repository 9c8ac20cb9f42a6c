# The values the paper reports (its Tables "Grasp success rate and learning speed across ablation
# conditions", "Zero-shot grasp success rates for unseen objects" and "Success rates of standing up
# and walking with object being grasped"), cited as such. scripts/report prints them beside ours.
# Rates are fractions; training_epochs is the paper's count of PPO epochs.
ablation:
  "CHWSC(6), D(1)":     {degree: "0..6", decoupling: individual, finger_object: 0.97, object_finger: 0.98, encapsulation: 0.97, success: 0.93, total_reward: 414376, training_epochs: 23907}
  "CHWSC(5), D(1)":     {degree: "0..5", decoupling: individual, finger_object: 0.97, object_finger: 0.96, encapsulation: 0.92, success: 0.89, total_reward: 421887, training_epochs: 32813}
  "CHWSC(4), D(1)":     {degree: "0..4", decoupling: individual, finger_object: 0.96, object_finger: 0.92, encapsulation: 0.69, success: 0.41, total_reward: 278800, training_epochs: 33094}
  "CHWSC(3), D(1)":     {degree: "0..3", decoupling: individual, finger_object: 0.86, object_finger: 0.56, encapsulation: 0.23, success: 0.08, total_reward: 221712, training_epochs: 11344}
  "CHWSC(2), D(1)":     {degree: "0..2", decoupling: individual, finger_object: 0.88, object_finger: 0.85, encapsulation: 0.75, success: 0.53, total_reward: 224928, training_epochs: 33750}
  "CHWSC(1), D(1)":     {degree: "0..1", decoupling: individual, finger_object: 0.90, object_finger: 0.78, encapsulation: 0.57, success: 0.47, total_reward: 233171, training_epochs: 24000}
  "CHWSC(0), D(1)":     {degree: "0", decoupling: individual, finger_object: 0.24, object_finger: 0.26, encapsulation: 0.10, success: 0.00, total_reward: 116098, training_epochs: 8344}
  "CHWSC(6), D(5)":     {degree: "0..6", decoupling: group, finger_object: 0.99, object_finger: 0.99, encapsulation: 0.86, success: 0.73, total_reward: 434384, training_epochs: 35719}
  "No CHWSC, D(1)":     {degree: "", decoupling: individual, finger_object: 0.22, object_finger: 0.50, encapsulation: 0.32, success: 0.00, total_reward: 240376, training_epochs: 37782}
  "Unconvoluted, D(1)": {degree: "", decoupling: individual, finger_object: 0.76, object_finger: 0.71, encapsulation: 0.57, success: 0.56, total_reward: 211278, training_epochs: 36563}
  "CHWSC(6), No D":     {degree: "0..6", decoupling: none, finger_object: 0.52, object_finger: 0.81, encapsulation: 0.64, success: 0.07, total_reward: 259932, training_epochs: 39750}
  "Neither":            {degree: "", decoupling: none, finger_object: 0.03, object_finger: 0.14, encapsulation: 0.03, success: 0.00, total_reward: 161759, training_epochs: 7407}
zero_shot:
  sphere: 0.98
  cuboid: 0.94
  cylinder: 0.93
  tetrahedron: 0.94
  octahedron: 0.93
  icosahedron: 0.94
composition:
  full72: {success: 1.00, label: "Same robot, 72 DoF"}
  passive32: {success: 0.96, label: "Same robot, non-actuated fingers, 32 DoF"}
  nofingers32: {success: 0.31, label: "Robot without fingers, 32 DoF", note: "76% got up but 45% fell"}
