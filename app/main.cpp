// ovoid — collision checking for ellipsoid-bound characters. Dispatches to the subcommands.
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "app/commands.h"
#include "core/error.h"
#include "io/options.h"
#include "render/context.h"

namespace {

struct Command {
  const char* name;
  int (*run)(const ovoid::cli::Args&);
  const char* summary;
};

const Command kCommands[] = {
    {"bench", ovoid::cli::run_bench, "the benchmark study: run time against error (writes DIR)"},
    {"classify", ovoid::cli::run_classify, "classify ellipsoid pairs from a CSV file"},
    {"check", ovoid::cli::run_check, "check a clip or scene for interpenetrating body ellipsoids"},
    {"diff", ovoid::cli::run_diff,
     "compare two check reports: new, fixed and changed collisions and contacts"},
    {"rig", ovoid::cli::run_rig, "write a clip's or scene's ellipsoid rig as an editable scene"},
    {"demo", ovoid::cli::run_demo, "the built-in demonstration (writes output/demo)"},
    {"fit", ovoid::cli::run_fit,
     "bounding ellipsoids of a mesh, compared with the minimum-volume one"},
    {"render", ovoid::cli::run_render, "draw ellipsoid pairs, clips and scenes as PNG images"},
    {"figures", ovoid::cli::run_figures, "draw the thesis's figures as PNG images"},
};

void print_usage(std::ostream& out) {
  out << "usage: ovoid COMMAND [options]   (ovoid COMMAND --help for each)\n\ncommands:\n";
  for (const Command& c : kCommands) {
    std::string name = c.name;
    name.resize(12, ' ');
    out << "  " << name << c.summary << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(std::cerr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(std::cout);
    return 0;
  }
  if (name == "--version") {
    std::cout << "ovoid " << OVOID_VERSION_STRING << '\n';
    return 0;
  }
  for (const Command& c : kCommands) {
    if (name != c.name) continue;
    const ovoid::cli::Args args(argv + 2, argv + argc);
    try {
      return c.run(args);
    } catch (const ovoid::cli::UsageError& e) {
      std::cerr << "ovoid " << name << ": " << e.what() << '\n';
    } catch (const ovoid::InputError& e) {
      std::cerr << "ovoid " << name << ": error: " << e.what() << '\n';
    } catch (const ovoid::render::RenderError& e) {
      std::cerr << "ovoid " << name << ": rendering failed: " << e.what() << '\n';
    } catch (const std::exception& e) {
      std::cerr << "ovoid " << name << ": internal error: " << e.what() << '\n';
    }
    return 2;
  }
  std::cerr << "ovoid: unknown command '" << name << "'\n";
  print_usage(std::cerr);
  return 2;
}
