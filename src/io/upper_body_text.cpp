#include "sweepwatch/io/upper_body_text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string>

#include "core/line_reader.hpp"
#include "sweepwatch/core/input_error.hpp"

namespace sweepwatch {
namespace {
constexpr std::array<Joint, 6> kColumns = {Joint::LWrist, Joint::RWrist, Joint::LElbow,
                                           Joint::RElbow, Joint::LShoulder, Joint::RShoulder};
constexpr std::array<const char*, 3> kAxes = {"x", "y", "z"};
}  // namespace

Recording read_upper_body_text(const std::filesystem::path& path, const UpperBodyTextOptions& o) {
  const std::string file = path.string();
  if (!(o.rate_hz > 0.0) || !std::isfinite(o.rate_hz))
    throw InputError(file, 0, "rate", "this format carries no timestamps: give the frame rate (--rate HZ)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file, 0, "", "cannot open");
  Recording rec;
  rec.source = file;
  rec.format = "upper-body-text";
  rec.nominal_rate_hz = o.rate_hz;
  detail::for_each_nonblank_line(in, [&](std::string_view line, std::size_t line_no) {
    std::array<double, 18> v{};
    std::size_t n = 0;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
      if (j > i) {
        if (n == v.size()) throw InputError(file, line_no, "", "more than 18 values");
        const std::string field = std::string(joint_name(kColumns[n / 3])) + "." + kAxes[n % 3];
        double x = 0.0;
        const auto res = std::from_chars(line.data() + i, line.data() + j, x);
        if (res.ec != std::errc() || res.ptr != line.data() + j)
          throw InputError(file, line_no, field, "'" + std::string(line.substr(i, j - i)) + "' is not a number");
        if (!std::isfinite(x)) throw InputError(file, line_no, field, "not finite");
        v[n++] = x;
      }
      i = j;
    }
    if (n != v.size())
      throw InputError(file, line_no, "", "expected 18 values, found " + std::to_string(n) + " (truncated line?)");
    SkeletonFrame f;
    f.timestamp = static_cast<double>(rec.frames.size()) / o.rate_hz;
    f.camera_id = o.camera_id;
    for (std::size_t k = 0; k < kColumns.size(); ++k) f.observe(kColumns[k], Eigen::Vector3d(v[3 * k], v[3 * k + 1], v[3 * k + 2]));
    f.observe(Joint::Neck, 0.5 * (f[Joint::LShoulder].position + f[Joint::RShoulder].position));
    rec.frames.push_back(f);
  });
  if (rec.frames.empty()) throw InputError(file, 0, "", "empty: no frames");
  return rec;
}

}  // namespace sweepwatch
