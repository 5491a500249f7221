#!/usr/bin/python3
"""seadyn demo driver: tows the attachment along a path with a turn (as table 8-4 does) and
pays out line for a while. Publishes nav_msgs/Odometry on ~odom (world frame) at ~rate Hz,
starting from the attachment node's published position, and std_msgs/Float64 on ~payout.

Parameters: ~node (deck node of the attachment, 11), ~speed (m/s, 5.40512 = table 8-4's
212.8 in/s), ~turn_start (s, 10), ~turn_duration (s, 5), ~turn_angle (deg, 30),
~payout_rate (m/s, 1), ~payout_start (s, 5), ~payout_duration (s, 10), ~rate (Hz, 50),
~state (the node's CableState topic), ~pause (the node's pause service).

When the node starts paused (demo.launch sets ~start_paused), the driver resumes it right after
its first Odometry message, so the tow starts with the cable (the deck's INIT gives every node
the tow velocity; a tow point held still meanwhile would let the cable overrun it).
"""
import math

import rospy
from nav_msgs.msg import Odometry
from seadyn.msg import CableState
from std_msgs.msg import Float64
from std_srvs.srv import SetBool


def main():
    rospy.init_node('seadyn_demo_driver')
    node = rospy.get_param('~node', 11)
    speed = rospy.get_param('~speed', 5.40512)
    turn_start = rospy.get_param('~turn_start', 10.0)
    turn_duration = rospy.get_param('~turn_duration', 5.0)
    turn_angle = math.radians(rospy.get_param('~turn_angle', 30.0))
    payout_rate = rospy.get_param('~payout_rate', 1.0)
    payout_start = rospy.get_param('~payout_start', 5.0)
    payout_duration = rospy.get_param('~payout_duration', 10.0)
    rate = rospy.get_param('~rate', 50.0)
    state_topic = rospy.get_param('~state', '/seadyn_node/state')
    pause_service = rospy.get_param('~pause', '/seadyn_node/pause')
    odom_pub = rospy.Publisher('~odom', Odometry, queue_size=10)
    payout_pub = rospy.Publisher('~payout', Float64, queue_size=10)

    s = rospy.wait_for_message(state_topic, CableState, timeout=60.0)
    i = list(s.node_ids).index(node)
    x, y, z = s.positions[i].x, s.positions[i].y, s.positions[i].z
    rospy.loginfo('demo driver: towing node %d from (%.2f, %.2f, %.2f) at %.2f m/s', node, x, y, z,
                  speed)
    # The node must hear the first Odometry (it is held where it is until then).
    deadline = rospy.Time.now() + rospy.Duration(10.0)
    while odom_pub.get_num_connections() == 0 and rospy.Time.now() < deadline:
        rospy.sleep(0.02)
    paused = s.status == CableState.STATUS_HELD
    start = rospy.Time.now()
    last = start
    r = rospy.Rate(rate)
    while not rospy.is_shutdown():
        now = rospy.Time.now()
        t = (now - start).to_sec()
        dt = (now - last).to_sec()
        last = now
        u = min(max((t - turn_start) / turn_duration, 0.0), 1.0)
        heading = math.pi - turn_angle * (3 * u * u - 2 * u * u * u)  # -X, turning smoothly
        vx, vy = speed * math.cos(heading), speed * math.sin(heading)
        x += vx * dt
        y += vy * dt
        m = Odometry()
        m.header.stamp = now
        m.header.frame_id = 'world'
        m.child_frame_id = 'tow_vehicle'
        m.pose.pose.position.x, m.pose.pose.position.y, m.pose.pose.position.z = x, y, z
        m.pose.pose.orientation.z = math.sin(heading / 2)
        m.pose.pose.orientation.w = math.cos(heading / 2)
        # Twist in the child frame (REP 105): forward speed along the vehicle's x.
        m.twist.twist.linear.x = speed
        m.twist.twist.angular.z = (-turn_angle * (6 * u - 6 * u * u) / turn_duration
                                   if 0.0 < u < 1.0 else 0.0)
        odom_pub.publish(m)
        if paused:
            try:
                rospy.wait_for_service(pause_service, 10.0)
                rospy.ServiceProxy(pause_service, SetBool)(False)
                rospy.loginfo('demo driver: resumed the node')
            except (rospy.ROSException, rospy.ServiceException) as e:
                rospy.logwarn('demo driver: could not resume the node: %s', e)
            paused = False
        paying = payout_start <= t < payout_start + payout_duration
        payout_pub.publish(Float64(payout_rate if paying else 0.0))
        r.sleep()


if __name__ == '__main__':
    try:
        main()
    except rospy.ROSInterruptException:
        pass
