// impnav: robot-arm control with reactive collision avoidance by artificial impedance.
#include <cstdio>
#include <exception>

#include <fmt/format.h>

#include "commands.hpp"
#include "impnav/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"impnav: robot-arm control with collision avoidance by artificial impedance"};
  app.require_subcommand(1);
  int status = impnav::cli::kExitOk;
  impnav::cli::addInspectCommand(app, status);
  impnav::cli::addRunCommand(app, status);
  impnav::cli::addPlotCommand(app, status);
  impnav::cli::addFiguresCommand(app, status);
  impnav::cli::addSweepCommand(app, status);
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
  } catch (const impnav::Error& e) {
    fmt::print(stderr, "impnav: error: {}\n", e.what());
    return impnav::cli::kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "impnav: error: {}\n", e.what());
    return impnav::cli::kExitBadInput;
  }
  return status;
}
