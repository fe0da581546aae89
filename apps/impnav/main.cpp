// impnav: robot-arm control with reactive collision avoidance by artificial impedance.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "impnav/core/error.hpp"
#include "impnav/io/interrupt.hpp"
#include "impnav/io/parse.hpp"

int main(int argc, char** argv) {
  CLI::App app{"impnav: robot-arm control with collision avoidance by artificial impedance"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("impnav ") + IMPNAV_VERSION);
  int status = impnav::cli::kExitOk;
  impnav::cli::addInspectCommand(app, status);
  impnav::cli::addRunCommand(app, status);
  impnav::cli::addPlotCommand(app, status);
  impnav::cli::addFiguresCommand(app, status);
  impnav::cli::addSweepCommand(app, status);
  impnav::cli::addViewCommand(app, status);
  // CLI11 says "A subcommand is required" or "The following arguments were not expected" without
  // naming the commands: say which word was not one and what the commands are.
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  const std::string commands = fmt::format("{}", fmt::join(names, ", "));
  if (argc < 2) {
    fmt::print(stderr, "impnav: error: a command is required: one of {} (impnav --help)\n",
               commands);
    return impnav::cli::kExitBadInput;
  }
  const std::string first = argv[1];
  if (!first.empty() && first[0] != '-' &&
      std::find(names.begin(), names.end(), first) == names.end()) {
    fmt::print(stderr, "impnav: error: '{}' is not a command; expected one of {} (impnav --help)\n",
               impnav::printableExcerpt(first), commands);
    return impnav::cli::kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One clear line, and the documented status for bad input.
    fmt::print(stderr, "impnav: error: {}\n", e.what());
    return impnav::cli::kExitBadInput;
  } catch (const impnav::Interrupted& e) {
    // Ctrl-C or a kill during a long command: it tidied up; say what was kept.
    fmt::print(stderr, "impnav: interrupted ({}): {}\n", impnav::signalName(impnav::interruptSignal()),
               e.what());
    return impnav::kExitInterrupted;
  } catch (const std::bad_alloc&) {
    // Not bad input: the machine ran out of memory (the temporary folder is already removed).
    fmt::print(stderr, "impnav: error: out of memory (std::bad_alloc); nothing was written for the "
                       "run in progress; free memory or raise the limit (ulimit -v) and retry\n");
    return impnav::cli::kExitOutOfMemory;
  } catch (const impnav::Error& e) {
    fmt::print(stderr, "impnav: error: {}\n", e.what());
    return impnav::cli::kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "impnav: error: {}\n", e.what());
    return impnav::cli::kExitBadInput;
  }
  return status;
}
