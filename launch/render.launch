<!-- render_node on a running (or bag-fed) pipeline: one env drawn to ns/image (rqt_image_view,
     RViz), optionally to an MJPG AVI (video:=FILE.avi) and PNGs (png_every:=N png_dir:=DIR).
     roslaunch humanoid_skills render.launch video:=output/env0.avi -->
<launch>
  <arg name="ns" default="sim"/>
  <arg name="env" default="0"/>
  <arg name="robot" default="full72"/>
  <arg name="object" default="cube"/>
  <arg name="video" default="" doc="AVI file to write (empty: none)"/>
  <arg name="frame_every" default="5" doc="a video frame every N states (5 at dt 5 ms: 40 fps of sim time)"/>
  <arg name="publish_every" default="5" doc="an image on ns/image every N states"/>
  <arg name="fps" default="40" doc="video frame rate (40 with frame_every 5 at dt 5 ms: real time)"/>
  <arg name="png_every" default="0" doc="a PNG every N states (0: none)"/>
  <arg name="png_dir" default="output/frames"/>
  <arg name="markers_every" default="$(arg publish_every)" doc="RViz markers (ns/markers) every N states (0: none)"/>
  <arg name="frame_id" default="world" doc="frame of the markers (the sim's world_frame)"/>
  <arg name="best_png" default="" doc="keep the frame of the env's highest best_score in this PNG (empty: off)"/>
  <arg name="best_score" default="finger_object_proximity" doc="a score name of feature_description, or success"/>
  <arg name="scenario_file" default="" doc="optional: its `render` section overrides these params"/>
  <group ns="$(arg ns)">
    <node pkg="humanoid_skills" type="render_node" name="render_node" output="screen">
      <param name="env" value="$(arg env)"/>
      <param name="robot_urdf" value="urdf/humanoid_$(arg robot).urdf"/>
      <param name="object_urdf" value="urdf/objects/$(arg object).urdf"/>
      <param name="video" value="$(arg video)"/>
      <param name="frame_every" value="$(arg frame_every)"/>
      <param name="publish_every" value="$(arg publish_every)"/>
      <param name="fps" value="$(arg fps)"/>
      <param name="png_every" value="$(arg png_every)"/>
      <param name="png_dir" value="$(arg png_dir)"/>
      <param name="markers_every" value="$(arg markers_every)"/>
      <param name="frame_id" value="$(arg frame_id)"/>
      <param name="best_png" value="$(arg best_png)"/>
      <param name="best_score" value="$(arg best_score)"/>
      <param name="scenario_file" value="$(arg scenario_file)"/>
    </node>
  </group>
</launch>
