#include "sweepwatch/net/skeleton_datagram.hpp"

#include "io/recording_record.hpp"
#include "net/datagram_json.hpp"

namespace sweepwatch {

struct SkeletonDatagramWriter::Document {
  nlohmann::ordered_json record;  // the recording's record, then "seq"
  detail::HeldJoints held;
  detail::DatagramSerializer serializer;
};

SkeletonDatagramWriter::SkeletonDatagramWriter() : document_(std::make_unique<Document>()) {}
SkeletonDatagramWriter::~SkeletonDatagramWriter() = default;

std::string_view SkeletonDatagramWriter::write(const SkeletonFrame& frame, std::uint64_t sequence) {
  detail::write_recording_record(frame, document_->record, document_->held);
  document_->record["seq"] = sequence;
  return document_->serializer.write(document_->record);
}

std::string encode_skeleton_datagram(const SkeletonFrame& frame, std::uint64_t sequence) {
  SkeletonDatagramWriter writer;
  return std::string(writer.write(frame, sequence));
}

}  // namespace sweepwatch
