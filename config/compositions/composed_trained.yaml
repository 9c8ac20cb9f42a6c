# The composed run with the trained policies of models/ (launch/pipeline.launch trained:=true, the
# main job's `make demo`): the one-hand grasp policy (models/grasp_hand_quick.pt, right arm + right
# hand) reaches and grasps while a pose policy keeps every other joint; when the env's grasp is
# closed (the docs/method.md §4 criterion), the grasp policy keeps only the right fingers (the same checkpoint, its finger
# outputs) and the stand-up policy (models/standup_quick.pt) takes the 32 body joints.
# Claims: groups (all, body, fingers, left_fingers, right_fingers) or joint names; "-NAME" takes a
# group or joint out of what the claims before it gave.
policies:
  grasp_hand:    {claims: [r_shoulder_x, r_shoulder_y, r_shoulder_z, r_elbow, r_wrist_x, r_wrist_y, r_wrist_z, right_fingers]}
  grasp_rest:    {claims: [all, -r_shoulder_x, -r_shoulder_y, -r_shoulder_z, -r_elbow, -r_wrist_x, -r_wrist_y, -r_wrist_z, -right_fingers]}
  grasp_fingers: {claims: [right_fingers]}   # the grasp policy keeps the hand closed around the object
  standup_body:  {claims: [body]}            # the stand-up policy takes the 32 body joints
  rest_fingers:  {claims: [left_fingers]}    # pose: the free hand
initial: [grasp_hand, grasp_rest]
watchdog_steps: 20     # an owner whose last action is older than this many steps: its joints hold
hold_damping: 2.0      # N m s/rad x (tau_max / 100 N m)
blend_steps: 10        # a new owner's command ramps linearly from the previous command over this many steps
rules:
  - name: grasp_to_standup
    milestone: grasp_success      # BatchFeatures.success: the docs/method.md §4 grasp criterion holds (1) or not (0)
    threshold: 1.0
    hold_steps: 5                 # hysteresis: the condition holds this many consecutive steps
    min_dwell: 50                 # and at least this many steps since the env's episode start
    stop: [grasp_hand, grasp_rest]
    start: [grasp_fingers, standup_body, rest_fingers]
  # Drop recovery: the grasp criterion gone for 100 consecutive steps (0.5 s) after the switch hands
  # the body back to the pose policy (it stops) and the arm and hand back to the grasp policy.
  - name: object_lost
    milestone: grasp_success
    threshold: 1.0
    below: true                   # the condition is milestone < threshold
    hold_steps: 100
    stop: [grasp_fingers, standup_body, rest_fingers]
    start: [grasp_hand, grasp_rest]
