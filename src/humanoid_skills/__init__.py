"""humanoid_skills' Python helpers: figures (plots), learning-curve tables (curves).

Installed by catkin_python_setup (setup.py); the scripts in scripts/ also find it from the source
tree. The message and service modules (humanoid_skills.msg, humanoid_skills.srv) are generated
beside it by catkin.
"""
