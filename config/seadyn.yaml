# seadyn_node parameters (all private, ~name). Every one is optional; the values below are the
# defaults unless noted. Topics and services are SI and ENU (REP 103/105).

# --- the model
# deck: a SEADYN deck file. Default: the shipped towed-body DYN deck
#   (config/decks/towed_body_dynamic.sdn: tables 8-1 + 8-4).
# deck: /path/to/deck.sdn
# deck_text: the deck itself (has precedence over deck).
solver: Newmark          # deck (the DYN's SOLU method), DIM, Newmark (implicit, iterated), TSSS
                         # (TSSS live stepping is not available yet: Newmark is used, with a note)
dt: 0.0                  # s: solver step; 0 = the DYN's TIME DT or estimated by the solver
apply_init: true         # apply the DYN's INIT velocities at start-up (and on reset)

# --- units and frames
# Unset, they are 1.0 for a named deck and 0.0254 / 4.448222 for the shipped default deck (inches,
# pounds); seadyn.launch sets them from its args.
length_unit: 1.0         # metres per deck length unit (0.0254 inches, 0.3048 feet)
force_unit: 1.0          # newtons per deck force unit (4.448222 pounds)
# deck_rotation: [1, 0, 0,  0, 0, 1,  0, -1, 0]   # deck axes -> world, row-major 3x3 (proper
#   rotation) or a quaternion [x, y, z, w]. Default: the smallest rotation sending the deck's
#   gravity direction (PROB IDIR) to -Z (Y down: X stays X, deck Z becomes world Y).
world_offset: [0.0, 0.0, 0.0]  # m: added after the rotation
world_frame: world       # frame of every output (ENU)
tf_prefix: seadyn/       # prefix of the node's tf frames (attachment_N, free_end, node_N)
tf_node_every: 0         # also publish every n-th node as a tf frame (0: none)

# --- stepping and output
publish_rate: 50.0       # Hz: output rate; the solver sub-steps on its own
realtime: true           # false: step as fast as possible (stamps run ahead of the clock).
                         # With use_sim_time: stepped by every /clock message, one state per
                         # period on the grid from the first message (deterministic: the same
                         # /clock sequence and inputs give the same states bit for bit)
start_paused: false      # start paused (publishing the start-up state); see ~pause

# --- inputs
# attachments: unset, the deck's tow point (the node its DYN's first MOVE moves) follows
#   nav_msgs/Odometry on ~tow_point/odom, held until the first message, or the tf frame
#   ~tow_point/frame when that is set (tow_point: {frame: boat}).
# attachments: deck nodes that follow a vehicle. Each: node (deck number), source (odometry,
#   pose or tf), topic (odometry/pose) or frame (tf), optional frame (the vehicle frame, for the
#   wrench), link (a link of robot_description hanging from that frame by fixed joints; its
#   offset is composed in) and offset [x, y, z] (m, in the link's/vehicle's frame).
# attachments:
#   - {node: 11, source: odometry, topic: /rexrov/pose_gt, frame: rexrov/base_link}
#   - {node: 11, source: tf, frame: rexrov/base_link, link: tow_point, offset: [0, 0, -0.2]}
attachment_offset: [0.0, 0.0, 0.0]  # m: the default offset of every attachment
odometry_twist_in_child_frame: true # nav_msgs/Odometry twist in child_frame_id (REP 105)
input_timeout: 1.0       # s without an accepted message: the input is held and reported stale
max_jump: 5.0            # m: an attachment point moving further than this (plus max_speed x dt)
max_speed: 50.0          # m/s   between two messages is rejected as an implausible jump
max_magnitude: 1.0e6     # any input number above this is rejected as implausible
payout_min_length: -1.0e30  # m: paid-out length stops (relative to start-up); the payout rate
payout_max_length: 1.0e30   #    (~payout_rate, std_msgs/Float64, m/s, + out) stops at them
current_profile: []      # depth (m below the surface), factor pairs for the uniform current
                         # (~current TwistStamped linear part, or ~current_vector Vector3Stamped)

# --- markers
tension_min: 0.0         # N: LINE_STRIP colour range (blue -> green -> red)
tension_max: 5000.0      # N
line_width: 0.05         # m
body_scale: 1.0          # multiplies the bodies' diameters (BODY records) for their spheres
min_body_diameter: 0.2   # m: a smaller body is drawn this big
show_seabed: true        # draw the deck's bottom limits (rigid or elastic seabed) under the cable

# --- services on demand (their own callback queue: stepping never waits for them)
# run_static (seadyn/RunStatic), load_deck (seadyn/LoadDeck), reset (std_srvs/Trigger),
# pause (std_srvs/SetBool);
# run_mode (seadyn/RunMode): MODE about the live state or a fresh LIVE equilibrium, the attached
#   and moved nodes held; returns omega, frequencies, periods, modal masses and shapes (SI, world
#   axes) and publishes the shapes latched on ~mode_shapes (MarkerArray, namespaces
#   "equilibrium", "mode_1", "mode_2", ...);
# run_check (seadyn/RunCheck): CHEK requests as deck records ("ANCH,1,1,1,,3000,1.5"), or the
#   deck's first CHEK subanalysis; returns demand, capacity, SAFAC, achieved factor and verdict
#   per request and publishes the report table latched on ~check_report (std_msgs/String).
