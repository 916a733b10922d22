# One joint of a skeleton frame (ROS 2 Humble; DDS type sweepwatch_msgs::msg::dds_::Joint_,
# idl/sweepwatch_msgs/msg/Joint_.idl). Position in the camera's frame (the frame's header.frame_id), m.
float64 x
float64 y
float64 z
# The tracker's confidence in [0, 1].
float32 confidence
# True when the tracker did not deliver this joint: x, y, z and confidence are then not read.
bool missing
