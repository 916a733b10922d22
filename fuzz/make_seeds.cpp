/// \file
/// Writes the seeds of the harnesses whose formats follow the code's own version: a robot sweep
/// cache (saved with the harness's key), a body profile and a JSONL recording of the first frames
/// of a bundled CMU recording. (The UR5 as URDF and the OpenPose / COCO-17 files, which do not
/// change with the code, are files in fuzz/seeds/.) Run at build time (fuzz/CMakeLists.txt):
///   fuzz_make_seeds OUT_DIR DATA_DIR   → OUT_DIR/<harness>/...

#include <cstdio>
#include <exception>
#include <filesystem>

#include "fuzz_cache_key.hpp"
#include "sweepwatch/io/bvh.hpp"
#include "sweepwatch/io/recording_jsonl.hpp"
#include "sweepwatch/skeleton/body_profile.hpp"
#include "sweepwatch/sweep/swept_volume.hpp"
#include "sweepwatch/sweep/voxel_grid.hpp"

using namespace sweepwatch;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fuzz_make_seeds OUT_DIR DATA_DIR\n");
    return 2;
  }
  try {
    const std::filesystem::path out = argv[1];
    const std::filesystem::path data = argv[2];
    for (const char* h : {"robot_sweep_cache", "body_profile", "recording_jsonl"})
      std::filesystem::create_directories(out / h);

    SweptVolume volume(0.05, 0.1);
    volume.append_interval(pack_voxel(0, 0, 16), {1.0, 1.5, 0});
    volume.append_interval(pack_voxel(0, 0, 16), {2.0, 2.25, 1});
    volume.append_interval(pack_voxel(-3, 4, 20), {1.25, 3.0, 5});
    save_robot_sweep(out / "robot_sweep_cache" / "small.sweep", fuzz::cache_key(), volume);

    save_body_profile(default_adult_profile(), out / "body_profile" / "default_adult.yaml");

    Recording walk = read_bvh(data / "mocap" / "cmu" / "07_01.bvh");
    walk.frames.resize(6);
    write_recording_jsonl(walk, out / "recording_jsonl" / "cmu_07_01_first_frames.jsonl");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_make_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
