<library path="lib/libhs_nodelets">
  <class name="humanoid_skills/SimNodelet" type="humanoid_skills::SimNodelet" base_class_type="nodelet::Nodelet">
    <description>ODE simulation of N humanoid envs (sim_node as a nodelet).</description>
  </class>
  <class name="humanoid_skills/FeatureNodelet" type="humanoid_skills::FeatureNodelet" base_class_type="nodelet::Nodelet">
    <description>ISDF, CHWSC, interaction scores and reward graph (feature_node as a nodelet).</description>
  </class>
  <class name="humanoid_skills/PolicyNodelet" type="humanoid_skills::PolicyNodelet" base_class_type="nodelet::Nodelet">
    <description>One policy of the composition (policy_node as a nodelet).</description>
  </class>
  <class name="humanoid_skills/ComposerNodelet" type="humanoid_skills::ComposerNodelet" base_class_type="nodelet::Nodelet">
    <description>Joint ownership, switching and command merge (composer_node as a nodelet).</description>
  </class>
  <class name="humanoid_skills/RenderNodelet" type="humanoid_skills::RenderNodelet" base_class_type="nodelet::Nodelet">
    <description>Draws one env to sensor_msgs/Image, an AVI and PNGs (render_node as a nodelet).</description>
  </class>
  <class name="humanoid_skills/TrainerNodelet" type="humanoid_skills::TrainerNodelet" base_class_type="nodelet::Nodelet">
    <description>PPO over topics (trainer_node as a nodelet; the training loop on its own thread).</description>
  </class>
</library>
