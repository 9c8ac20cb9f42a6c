# Joint ownership and switch rules of the composer (docs/method.md §8 composition; ros_control-style claims).
# Claims: "all", "body", "fingers", "left_fingers", "right_fingers" or explicit actuated joint names.
policies:
  grasp_all:     {claims: [all]}       # reach and grasp: every joint at episode start
  grasp_fingers: {claims: [fingers]}   # the grasp policy keeps the 40 finger joints
  standup_body:  {claims: [body]}      # the stand-up policy takes the 32 body joints
initial: [grasp_all]
watchdog_steps: 20     # an owner whose last action is older than this many steps: its joints hold
hold_damping: 2.0      # N m s/rad x (tau_max / 100 N m): hold torque = -hold_damping x tau_max/100 x qd, clamped
blend_steps: 10        # a new owner's command ramps linearly from the previous command over this many steps
rules:
  - name: grasp_to_standup
    milestone: contact_fraction   # trigger: this milestone's reward (BatchFeatures.milestone_reward) ...
    threshold: 0.2                # ... at or above this (the paper: the last milestone passes)
    hold_steps: 5                 # hysteresis: the condition holds this many consecutive steps
    min_dwell: 50                 # and at least this many steps since the env's episode start or last switch
    stop: [grasp_all]
    start: [grasp_fingers, standup_body]
