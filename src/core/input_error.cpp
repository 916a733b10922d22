#include "sweepwatch/core/input_error.hpp"

namespace sweepwatch {
namespace {
std::string compose(const std::string& file, std::size_t line, const std::string& field, const std::string& message) {
  std::string s;
  s.reserve(file.size() + field.size() + message.size() + 32);
  s.append(file);
  if (line > 0) s.append(":").append(std::to_string(line));
  s.append(": ");
  if (!field.empty()) s.append(field).append(": ");
  s.append(message);
  return s;
}
}  // namespace

InputError::InputError(std::string file, std::size_t line, std::string field, const std::string& message)
    : std::runtime_error(compose(file, line, field, message)), file_(std::move(file)), line_(line), field_(std::move(field)) {}

}  // namespace sweepwatch
