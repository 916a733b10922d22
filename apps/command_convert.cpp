// sweepwatch convert IN OUT.jsonl: any skeleton source as a sweepwatch recording.

#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "source_options.hpp"
#include "sweepwatch/io/recording_jsonl.hpp"

namespace sweepwatch::app {

Command add_convert_command(CLI::App& program) {
  struct ConvertArgs {
    SourceArgs source;
    std::string out;
  };
  auto a = std::make_shared<ConvertArgs>();
  CLI::App* cmd = program.add_subcommand("convert", "convert any skeleton source to a sweepwatch recording (.jsonl)");
  a->source.add_to(*cmd, "IN", "skeleton source");
  cmd->add_option("OUT", a->out, "output recording (.jsonl)")->required();
  return {cmd, [a] {
            const Recording rec = a->source.read();
            write_recording_jsonl(rec, a->out);
            std::cout << "wrote " << rec.frames.size() << " frames to " << a->out << "\n";
            return 0;
          }};
}

}  // namespace sweepwatch::app
