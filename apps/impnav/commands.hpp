// The impnav command line: one function per subcommand, each in its own file, registering its
// options on the CLI11 app. main.cpp maps every failure onto the documented exit statuses:
// 0 success, 1 out of memory, 2 bad input (nothing written), 3 a run that blew up, 130 interrupted
// (SIGINT or SIGTERM; impnav::kExitInterrupted, io/interrupt.hpp).
#pragma once

#include <CLI/CLI.hpp>

namespace impnav::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitOutOfMemory = 1;  // std::bad_alloc: the machine, not the input
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitRunFailed = 3;

// Each add* registers a subcommand; its callback stores the exit status in `status`.
void addInspectCommand(CLI::App& app, int& status);
void addRunCommand(CLI::App& app, int& status);
void addPlotCommand(CLI::App& app, int& status);     // apps/impnav/plot.cpp
void addFiguresCommand(CLI::App& app, int& status);  // apps/impnav/figures.cpp
void addSweepCommand(CLI::App& app, int& status);
void addViewCommand(CLI::App& app, int& status);    // apps/impnav/view.cpp

}  // namespace impnav::cli
