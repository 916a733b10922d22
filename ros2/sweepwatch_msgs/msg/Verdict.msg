# The watchdog's verdict (ROS 2 Humble; DDS type sweepwatch_msgs::msg::dds_::Verdict_ on
# rt/sweepwatch/verdict, i.e. the ROS topic /sweepwatch/verdict; idl/sweepwatch_msgs/msg/Verdict_.idl).
# Published for every frame and at least once per camera period (the heartbeat): a receiver that
# misses two must stop the robot. std_msgs/Bool on /sweepwatch/stop and std_msgs/Float64 on
# /sweepwatch/speed_scale carry the same verdict for drivers that take only those.

uint8 CLEAR=0
uint8 SLOW=1
uint8 STOP=2

# The monitor's event number: increasing; a receiver drops one below the last it heard.
uint64 sequence
# The event's time on the cell's schedule clock, s.
float64 time
# CLEAR, SLOW or STOP.
uint8 verdict
# Why, as the events file says it: "no collision predicted", "collision predicted", "no data",
# "frame rejected, previous verdict held", "frame time not increasing, dropped", "sweep failed",
# "frames cannot be one body", "resuming", "no robot state", "robot off schedule", "too many people".
# With several people watched, the cell's verdict (the most severe person's); the time to contact,
# body part and link below are that person's. Which person is not said here (the events file does).
string reason
# The commanded speed scale in [0, 1]: 0 with STOP, 1 with CLEAR.
float64 speed_scale
# With a predicted contact: seconds until it, the body part and the robot link (1-6);
# otherwise +inf, "" and 0.
float64 time_to_contact
string body_part
int32 link
