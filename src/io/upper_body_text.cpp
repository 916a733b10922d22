#include "sweepwatch/io/upper_body_text.hpp"

#include <array>
#include <cmath>
#include <string>

#include "core/text_reader.hpp"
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
  detail::LineReader in(path, detail::LineReader::Blank::Skip);
  Recording rec;
  rec.source = file;
  rec.format = "upper-body-text";
  rec.nominal_rate_hz = o.rate_hz;
  // A last line without a final newline is refused (LineReader's default): a number cut there would be read cut.
  while (in.next()) {
    const std::size_t line_no = in.number();
    std::array<double, 18> v{};
    std::size_t n = 0;
    for (detail::FieldReader fields(in.text()); fields.next();) {
      if (n == v.size()) throw InputError(file, line_no, "", "more than 18 values");
      v[n] = fields.number(file, line_no, std::string(joint_name(kColumns[n / 3])) + "." + kAxes[n % 3]);
      ++n;
    }
    if (n != v.size())
      throw InputError(file, line_no, "", "expected 18 values, found " + std::to_string(n) + " (truncated line?)");
    SkeletonFrame f;
    f.timestamp = static_cast<double>(rec.frames.size()) / o.rate_hz;
    f.camera_id = o.camera_id;
    for (std::size_t k = 0; k < kColumns.size(); ++k) f.observe(kColumns[k], Eigen::Vector3d(v[3 * k], v[3 * k + 1], v[3 * k + 2]));
    f.observe(Joint::Neck, 0.5 * (f[Joint::LShoulder].position + f[Joint::RShoulder].position));
    rec.frames.push_back(f);
  }
  if (rec.frames.empty()) throw InputError(file, 0, "", "empty: no frames");
  return rec;
}

}  // namespace sweepwatch
