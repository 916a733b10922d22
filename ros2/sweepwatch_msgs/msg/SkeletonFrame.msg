# One camera's skeleton of one person at one instant (ROS 2 Humble; DDS type
# sweepwatch_msgs::msg::dds_::SkeletonFrame_ on rt/sweepwatch/skeleton_frames, i.e. the ROS topic
# /sweepwatch/skeleton_frames; idl/sweepwatch_msgs/msg/SkeletonFrame_.idl).

uint8 JOINT_COUNT=18

# stamp: the tracker's time of the image on the cell's shared clock (PTP or chrony);
# frame_id: the camera's frame, e.g. camera_0.
std_msgs/Header header
# The camera's id in the cell file (cameras[].id): its T_world_camera places the joints.
uint32 camera
# The tracked person's id (0 when the tracker follows one).
uint32 person
# The sender's sequence number for this (camera, person): increasing by one per frame.
uint64 sequence
# COCO-18 order: nose, neck, right shoulder, right elbow, right wrist, left shoulder, left elbow,
# left wrist, right hip, right knee, right ankle, left hip, left knee, left ankle, right eye,
# left eye, right ear, left ear.
Joint[18] joints
