// sweepwatch inspect SOURCE: frames, rate, missing joints, rejections and repairs of a source.

#include <iostream>
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

#include "command.hpp"
#include "source_options.hpp"
#include "sweepwatch/io/inspection.hpp"
#include "sweepwatch/skeleton/body_profile.hpp"

namespace sweepwatch::app {

Command add_inspect_command(CLI::App& program) {
  struct InspectArgs {
    SourceArgs source;
    std::string profile;
  };
  auto a = std::make_shared<InspectArgs>();
  CLI::App* cmd = program.add_subcommand("inspect", "read a skeleton source and report frames, rate, missing joints, rejections, repairs");
  a->source.add_to(*cmd, "SOURCE", "recording (.jsonl), BVH, OpenPose .json or folder, COCO-17 .json, upper-body .txt");
  cmd->add_option("--profile", a->profile, "body profile (YAML) for the filter; default: the built-in adult profile")->check(CLI::ExistingFile);
  return {cmd, [a] {
            const Recording rec = a->source.read();
            BodyProfile profile = default_adult_profile();
            if (!a->profile.empty()) {
              profile = load_body_profile(a->profile);
              spdlog::info("body profile '{}' from {}", profile.name, a->profile);
            }
            std::cout << format_inspection(inspect(rec, profile));
            return 0;
          }};
}

}  // namespace sweepwatch::app
