#pragma once
/// \file
/// Readers of 3-D keypoint JSON written by pose estimators:
/// - OpenPose: one file per frame, `people[].pose_keypoints_3d` as x,y,z,c quadruples
///   (0,0,0,0 = missing), COCO-18 (72 numbers) or BODY_25 (100 numbers) recognised by length;
/// - COCO-17 (MMPose / RTMPose / YOLO-pose order): MMPose's prediction file, a list of
///   `{"frame_id", "instances": [{"keypoints": [[x,y,z] x 17], "keypoint_scores": [17]}]}`
///   (or that list under "instance_info"), the neck synthesised as the shoulders' midpoint only
///   when both are present.
/// Neither format carries time: frames are timed by index / rate_hz.

#include <filesystem>

#include "sweepwatch/io/recording.hpp"

namespace sweepwatch {

/// Options shared by the keypoint readers.
struct KeypointReadOptions {
  double rate_hz = 0.0;        ///< required (> 0): the formats carry no time
  double unit_m = 1.0;         ///< metres per file unit (OpenPose's 3-D module writes mm when calibrated in mm: 0.001)
  std::uint32_t camera_id = 0;
};

/// Reads one OpenPose JSON file (a single frame) or a folder of them in file-name order. Several
/// people: one skeleton per `person_id` when the ids are tracked (>= 0), otherwise only the first,
/// with a warning. BODY_25 is mapped to COCO-18; its MidHip is used only to check the hips: when
/// both hips and MidHip are present and MidHip is more than 5 cm from the hips' midpoint, the
/// hips are marked missing (counted as a warning). Throws InputError naming file and field on
/// malformed JSON, an unknown layout, non-finite numbers or an empty folder.
Recording read_openpose_json(const std::filesystem::path& file_or_folder, const KeypointReadOptions& options);

/// Reads an MMPose-style COCO-17 prediction file (see the file comment). Throws InputError naming
/// file, frame and field on malformed input, 2-D keypoints, a wrong keypoint count, non-finite
/// numbers or frame ids going backwards.
Recording read_coco17_json(const std::filesystem::path& file, const KeypointReadOptions& options);

}  // namespace sweepwatch
