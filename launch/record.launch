<!-- Records a running experiment: every batch topic, description topic and ownership event of
     namespace ns (state, state_joints, features, command, policies/*/action, sim_description,
     feature_description, owner_map, ownership_switch, observation_layout) and training_stats.
     roslaunch humanoid_skills record.launch bag:=output/run.bag   (readable by rosbag info, rostopic echo -b)
     Start it with (or before) the pipeline: rosbag polls for new topics about once a second. -->
<launch>
  <arg name="ns" default="sim"/>
  <arg name="bag" doc="output bag file"/>
  <arg name="limit" default="0" doc="stop after this many messages per topic (0: until shut down)"/>
  <arg name="duration" default="" doc="stop and close the bag after this long (e.g. 30, 2m); empty: until shut down"/>
  <arg name="required" default="false" doc="true: shut the launch down when the recording ends"/>
  <node pkg="rosbag" type="record" name="record_$(arg ns)" output="log" required="$(arg required)"
        args="$(eval '-O ' + bag + ' --limit=' + str(limit) + ('' if str(duration) == '' else ' --duration=' + str(duration)) + ' -e /' + ns + '/(state|state_joints|features|command|sim_description|feature_description|owner_map|ownership_switch|observation_layout) /' + ns + '/policies/.*/action /training_stats')"/>
</launch>
