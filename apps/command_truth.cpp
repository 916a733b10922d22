// sweepwatch truth SCENARIO: the scenario's ground-truth contacts.

#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "sweepwatch/eval/evaluation.hpp"
#include "sweepwatch/scenario/scenario.hpp"
#include "sweepwatch/sim/ground_truth.hpp"

namespace sweepwatch::app {

Command add_truth_command(CLI::App& program) {
  auto scenario = std::make_shared<std::string>();
  CLI::App* cmd = program.add_subcommand(
      "truth", "print a scenario's ground-truth contacts and its body model (capsules, 2 ms steps; every BVH bone when the source is BVH)");
  cmd->add_option("SCENARIO", *scenario, "scenario file (YAML)")->required()->check(CLI::ExistingFile);
  return {cmd, [scenario] {
            const Scenario s = load_scenario(*scenario);
            const GroundTruth gt = scenario_ground_truth(s);
            std::cout << s.name << ": " << describe_truth(gt) << "\n  closest: " << describe_closest_approach(gt)
                      << "\n  body: " << describe_truth_model(gt) << "\n";
            for (const ContactInterval& c : gt.contacts) std::cout << "  contact " << describe_contact(c) << "\n";
            return 0;
          }};
}

}  // namespace sweepwatch::app
