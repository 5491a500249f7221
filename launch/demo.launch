<launch>
  <!-- The demo: seadyn_node on a towed-body deck (inches and pounds) with a demo driver that
       tows the attachment (node 11) along a path with a turn, as table 8-4 does, and pays out
       line for a while (when the deck has a PAYO record). rviz optional.
       roslaunch seadyn demo.launch rviz:=true -->
  <arg name="deck" default="$(find seadyn)/config/decks/towed_body_dynamic.sdn"/>
  <arg name="attachment_node" default="11"/>
  <arg name="realtime" default="true"/>
  <arg name="publish_rate" default="50"/>
  <arg name="solver" default="Newmark"/>
  <arg name="rviz" default="false"/>
  <!-- Every n-th node also as a tf frame (0: only the attachment and the free end). -->
  <arg name="tf_node_every" default="0"/>
  <arg name="use_sim_time" default="false"/>
  <!-- The deck's units and the marker scale (defaults: the inch-pound towed-body deck), the
       driver's tow speed (m/s) and payout (m/s for payout_duration s). -->
  <arg name="length_unit" default="0.0254"/>
  <arg name="force_unit" default="4.448222"/>
  <!-- The colour range (N): the steady tow's tensions are 2,480-2,930 N (bottom to top). -->
  <arg name="tension_min" default="2300"/>
  <arg name="tension_max" default="3100"/>
  <arg name="line_width" default="0.3"/>
  <arg name="speed" default="5.40512"/>
  <arg name="payout_rate" default="1.0"/>
  <arg name="payout_duration" default="10.0"/>
  <param name="use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="seadyn" type="seadyn_node" name="seadyn_node" output="screen" required="true">
    <rosparam command="load" file="$(find seadyn)/config/seadyn.yaml"/>
    <param name="deck" value="$(arg deck)"/>
    <param name="length_unit" value="$(arg length_unit)"/>
    <param name="force_unit" value="$(arg force_unit)"/>
    <param name="tension_min" value="$(arg tension_min)"/>
    <param name="tension_max" value="$(arg tension_max)"/>
    <param name="line_width" value="$(arg line_width)"/>
    <param name="min_body_diameter" value="2.0"/>  <!-- the 0.3 m towed body, visible at 100 m -->
    <param name="realtime" value="$(arg realtime)"/>
    <param name="publish_rate" value="$(arg publish_rate)"/>
    <param name="solver" value="$(arg solver)"/>
    <param name="tf_node_every" value="$(arg tf_node_every)"/>
    <!-- Paused until the demo driver's first Odometry (the driver resumes it): the deck's INIT
         starts every node at the tow speed, so the tow point must move from the first step. -->
    <param name="start_paused" value="true"/>
    <rosparam subst_value="true">
      attachments: [{node: $(arg attachment_node), source: odometry, topic: /demo_driver/odom, frame: tow_vehicle}]
    </rosparam>
    <remap from="~payout_rate" to="/demo_driver/payout"/>
  </node>
  <node pkg="seadyn" type="demo_driver.py" name="demo_driver" output="screen">
    <param name="node" value="$(arg attachment_node)"/>
    <param name="speed" value="$(arg speed)"/>
    <param name="payout_rate" value="$(arg payout_rate)"/>
    <param name="payout_duration" value="$(arg payout_duration)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find seadyn)/config/seadyn.rviz"/>
</launch>
