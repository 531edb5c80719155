#pragma once
// acto::app::run, the main() of acto's programs: parses the command line, runs the program's
// body, and turns every way the program can end into one exit status and at most one message
// ("<program>: <what>" on stderr), so that no exception reaches main's caller:
//   0  success, or --help / -h (each flag's meaning and default, on stdout)
//   1  a failure once the run is under way (after Run::begin_stepping(): a step's acto::error,
//      a disk that fills up while writing frames)
//   2  bad input: an unknown flag, a bad value, a usage_error, or any exception before the run
//      begins (a scene that cannot be built, an unwritable output)
// CLI11 rather than Boost.Program_options: header-only, --help lists every flag with its
// description, and a flag can check its own value as it is parsed (acto_app/flags.hpp).
//
// Usage:
//   #include "acto_app/flags.hpp"
//   #include "acto_app/output.hpp"
//   #include "acto_app/program.hpp"
//
//   int main(int argc, char** argv) {
//     CLI::App cli{"What the program does, in a sentence.", "acto_example"};
//     double time = 4;
//     std::size_t filaments = 1000;
//     std::string out = "example-run";
//     acto::app::add_positive(cli, "--time", time, "simulated time (s)");
//     acto::app::add_count(cli, "--filaments", filaments, "number of filaments", std::size_t(1), std::size_t(10'000'000));
//     acto::app::add_text(cli, "--out", out, "output directory")->type_name("DIR");
//     return acto::app::run(argc, argv, cli, [&](acto::app::Run& run) {
//       acto::app::require_writable_directory("--out", out);  // usage_error: exit 2
//       auto scene = make_scene(filaments);                    // acto::error here: exit 2
//       run.begin_stepping();
//       while (scene.time() < time) integrate.step(scene);     // acto::error here: exit 1
//       return 0;
//     });
//   }
#include <CLI/CLI.hpp>

#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <type_traits>
#include <utility>

#include "acto_app/usage_error.hpp"

namespace acto::app {

/// What the body tells run() about its progress: failures after begin_stepping() are the run's
/// (exit 1), failures before it the input's (exit 2).
class Run {
 public:
  /// Marks the end of the setup: the input was good, the run is under way.
  void begin_stepping() noexcept { stepping_ = true; }
  bool stepping() const noexcept { return stepping_; }

 private:
  bool stepping_ = false;
};

namespace detail {

inline std::string program_name(const CLI::App& app, int argc, char** argv) {
  if (!app.get_name().empty()) return app.get_name();
  return argc > 0 ? std::filesystem::path(argv[0]).filename().string() : std::string("program");
}

// The body may take a Run& or nothing, and return an exit status or nothing (0).
template <class Body>
int call_body(Body& body, Run& run) {
  if constexpr (std::is_invocable_v<Body&, Run&>) {
    if constexpr (std::is_void_v<std::invoke_result_t<Body&, Run&>>) {
      body(run);
      return 0;
    } else {
      return body(run);
    }
  } else if constexpr (std::is_void_v<std::invoke_result_t<Body&>>) {
    body();
    return 0;
  } else {
    return body();
  }
}

}  // namespace detail

/// Parses argv with `app`, then runs `body` (callable as int(Run&), void(Run&), int() or
/// void()); returns the exit status listed at the top of this header.
template <class Body>
int run(int argc, char** argv, CLI::App& app, Body&& body) {
  const std::string name = detail::program_name(app, argc, argv);
  const auto fail = [&](const char* what, int status) {
    std::cout.flush();  // what the program printed so far comes before the message
    std::cerr << name << ": " << what << '\n';
    return status;
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help: on stdout
    fail(e.what(), 2);
    std::cerr << "Run with --help for more information.\n";
    return 2;
  } catch (const std::exception& e) {
    return fail(e.what(), 2);
  }
  Run stage;
  try {
    const int status = detail::call_body(body, stage);
    std::cout.flush();
    return status;
  } catch (const usage_error& e) {
    return fail(e.what(), 2);
  } catch (const std::exception& e) {  // acto::error, std::filesystem::filesystem_error, bad_alloc...
    return fail(e.what(), stage.stepping() ? 1 : 2);
  } catch (...) {
    return fail("unknown exception", stage.stepping() ? 1 : 2);
  }
}

}  // namespace acto::app
