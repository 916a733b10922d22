// sweepwatch calibrate RECORDING: a body profile (segment lengths, tolerances) and its histograms.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "source_options.hpp"
#include "sweepwatch/core/number_format.hpp"
#include "sweepwatch/skeleton/body_profile.hpp"
#include "sweepwatch/skeleton/calibration.hpp"

namespace sweepwatch::app {

Command add_calibrate_command(CLI::App& program) {
  struct CalibrateArgs {
    SourceArgs source;
    std::string out = "body_profile.yaml";
    std::string csv;
    std::string svg;
    std::string name = "calibrated";
    CalibrationOptions options;
  };
  auto a = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = program.add_subcommand("calibrate", "measure a body profile (segment lengths, tolerances, histograms) from a recording");
  a->source.add_to(*cmd, "RECORDING", "skeleton source taken under good conditions");
  cmd->add_option("-o,--output", a->out, "body profile to write (YAML)")->capture_default_str();
  cmd->add_option("--name", a->name, "profile name")->capture_default_str();
  cmd->add_option("--histograms-csv", a->csv, "histogram CSV (default: OUTPUT with .histograms.csv)");
  cmd->add_option("--histograms-svg", a->svg, "histogram image (default: OUTPUT with .histograms.svg)");
  cmd->add_option("-k,--k-sigma", a->options.k_sigma, "tolerance = k * standard deviation")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--floor", a->options.tolerance_floor_m, "smallest tolerance, metres")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--ceiling", a->options.tolerance_ceiling_m, "largest tolerance, metres")->check(CLI::PositiveNumber)->capture_default_str();
  return {cmd, [a] {
            const Recording rec = a->source.read();
            BodyProfile base = default_adult_profile();
            base.name = a->name;
            const Calibration cal = calibrate(rec.frames, base, a->options);
            const std::filesystem::path out(a->out);
            const std::string csv = a->csv.empty() ? std::filesystem::path(out).replace_extension(".histograms.csv").string() : a->csv;
            const std::string svg = a->svg.empty() ? std::filesystem::path(out).replace_extension(".histograms.svg").string() : a->svg;
            save_body_profile(cal.profile, out);
            write_histograms_csv(cal, csv);
            write_histograms_svg(cal, svg);
            std::printf("%-12s %8s %9s %9s %9s\n", "segment", "samples", "mean_m", "sd_m", "tol_m");
            for (Segment s : kAllSegments) {
              const SegmentLimits& l = cal.profile[s];
              std::printf("%-12s %8zu %s %s %s%s\n", std::string(segment_name(s)).c_str(), l.samples, format_fixed(l.nominal_m, 4, 9).c_str(),
                          format_fixed(l.stddev_m, 4, 9).c_str(), format_fixed(l.tolerance_m, 4, 9).c_str(),
                          l.samples == 0 ? "  (not measured: default kept)" : "");
            }
            std::cout << "wrote " << a->out << ", " << csv << ", " << svg << "\n";
            return 0;
          }};
}

}  // namespace sweepwatch::app
