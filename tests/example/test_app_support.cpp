// apps/support (acto_app/*): the programs' flags refuse and accept what their headers say, run()
// maps each way a program ends to its exit status and message, the output checks refuse what
// cannot be written before any work, and the progress line holds no '\r' outside a terminal.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include "acto/core/error.hpp"
#include "acto_app/flags.hpp"
#include "acto_app/output.hpp"
#include "acto_app/program.hpp"
#include "acto_app/progress.hpp"

namespace app_support {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("acto_app_support_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  return dir;
}

// Runs acto::app::run on `args` with stdout and stderr captured.
struct Outcome {
  int status;
  std::string out, err;
};
template <class Body>
Outcome run(CLI::App& cli, std::vector<std::string> args, Body body) {
  args.insert(args.begin(), "prog");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream out, err;
  auto* old_out = std::cout.rdbuf(out.rdbuf());
  auto* old_err = std::cerr.rdbuf(err.rdbuf());
  const int status = acto::app::run(static_cast<int>(argv.size()), argv.data(), cli, body);
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  return {status, out.str(), err.str()};
}

TEST_CASE("parse_real takes from_chars' numbers and a leading '+', nothing else", "[app]") {
  CHECK(acto::app::parse_real("--x", "+0.5") == 0.5);
  CHECK(acto::app::parse_real("--x", "0.004") == 0.004);  // the double std::stod gives
  CHECK(acto::app::parse_real("--x", "-2e-3") == -2e-3);
  CHECK(acto::app::parse_real("--x", "+.25") == 0.25);
  for (const char* bad : {"", "+", "++1", "+-1", "1e", "0x10", " 1", "1 ", "abc", "1.5.2"})
    CHECK_THROWS_WITH(acto::app::parse_real("--x", bad), Catch::Contains("is not a number"));
  for (const char* bad : {"nan", "inf", "-inf", "+inf", "1e999"})
    CHECK_THROWS_AS(acto::app::parse_real("--x", bad), CLI::ValidationError);
}

TEST_CASE("parse_count: integers, integral reals, the range in the message", "[app]") {
  using acto::app::parse_count;
  CHECK(parse_count("--n", "+12", 0, 100) == 12);
  CHECK(parse_count("--n", "1e2", 0, 100) == 100);
  CHECK(parse_count("--n", "010", 0, 100) == 10);  // decimal, not octal
  CHECK(parse_count("--seed", "18446744073709551615", std::uint64_t(0), UINT64_MAX) == UINT64_MAX);
  CHECK_THROWS_WITH(parse_count("--n", "-1", std::size_t(0), std::size_t(10)),
                    "--n = -1 is out of range: expected an integer in [0, 10]");
  CHECK_THROWS_WITH(parse_count("--n", "11", 0, 10), "--n = 11 is out of range: expected an integer in [0, 10]");
  CHECK_THROWS_WITH(parse_count("--n", "1.5", 0, 10), "--n = 1.5 is not an integer: expected an integer in [0, 10]");
  CHECK_THROWS_WITH(parse_count("--n", "1e30", std::int64_t(0), INT64_MAX), Catch::Contains("is out of range"));
  CHECK_THROWS_WITH(parse_count("--n", "0x1", 0, 10), Catch::Contains("is not an integer"));
}

TEST_CASE("flags: values set, defaults in --help, refusals named, exit 2", "[app]") {
  enum class Solver { cg, bicgstab };
  double time = 4, ratio = 0.5;
  std::size_t filaments = 1000;
  bool steric = true;
  Solver solver = Solver::cg;
  std::vector<double> at;
  std::string out = "run";
  CLI::App cli{"A test program.", "prog"};
  acto::app::add_positive(cli, "--time", time, "simulated time (s)");
  acto::app::add_real(cli, "--ratio", ratio, "a ratio", 0, 1);
  acto::app::add_count(cli, "--filaments", filaments, "filaments", std::size_t(1), std::size_t(100));
  acto::app::add_switch(cli, "--steric", steric, "steric repulsion");
  acto::app::add_choice(cli, "--solver", solver, "Krylov solver", {{"cg", Solver::cg}, {"bicgstab", Solver::bicgstab}});
  acto::app::add_reals(cli, "--at", at, "times (s)", 0);
  acto::app::add_text(cli, "--out", out, "output directory")->type_name("DIR");
  auto nothing = [] {};

  const auto help = run(cli, {"--help"}, nothing);
  CHECK(help.status == 0);
  CHECK(help.err.empty());
  CHECK_THAT(help.out, Catch::Contains("Usage: prog") && Catch::Contains("--time REAL") &&
                           Catch::Contains("simulated time (s) [default: 4]") && Catch::Contains("[default: 0.5]") &&
                           Catch::Contains("--filaments INT") && Catch::Contains("--steric on|off") &&
                           Catch::Contains("steric repulsion [default: on]") && Catch::Contains("--solver cg|bicgstab") &&
                           Catch::Contains("Krylov solver [default: cg]") && Catch::Contains("--at X1,X2,...") &&
                           Catch::Contains("--out DIR") && Catch::Contains("[default: run]"));

  const auto good = run(cli, {"--time", "+0.5", "--ratio=1", "--filaments", "1e2", "--steric", "off", "--solver", "bicgstab",
                              "--at", "10,+20.5,0", "--out", "elsewhere"},
                        nothing);
  CHECK(good.status == 0);
  CHECK(time == 0.5);
  CHECK(ratio == 1);
  CHECK(filaments == 100);
  CHECK_FALSE(steric);
  CHECK(solver == Solver::bicgstab);
  CHECK(at == std::vector<double>{10, 20.5, 0});
  CHECK(out == "elsewhere");

  const std::vector<std::pair<std::vector<std::string>, std::string>> refusals{
      {{"--time", "0"}, "prog: --time = 0 is out of range: expected a finite value > 0"},
      {{"--time", "-1"}, "--time = -1 is out of range"},
      {{"--time", "abc"}, "--time = abc is not a number"},
      {{"--ratio", "1.5"}, "--ratio = 1.5 is out of range: expected a value in [0, 1]"},
      {{"--filaments", "0"}, "--filaments = 0 is out of range: expected an integer in [1, 100]"},
      {{"--steric", "yes"}, "--steric = yes: expected on or off"},
      {{"--solver", "gmres"}, "--solver = gmres: expected cg or bicgstab"},
      {{"--at", "1,,2"}, "--at = 1,,2 holds '', not a finite number: expected comma-separated numbers >= 0"},
      {{"--at", "1,-2"}, "--at = 1,-2 holds -2, out of range"},
      {{"--out", ""}, "--out: expected a non-empty value"},
      {{"--time"}, "--time"},
      {{"--bogus"}, "prog: The following argument was not expected: --bogus"},
      {{"abc"}, "The following argument was not expected: abc"}};
  for (const auto& [args, message] : refusals) {
    INFO(args.front());
    const auto r = run(cli, args, nothing);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Contains(message) && Catch::Contains("Run with --help"));
  }
}

TEST_CASE("run: 0 on success, 2 before begin_stepping, 1 after, no exception escapes", "[app]") {
  CLI::App cli{"A test program.", "prog"};
  const auto ok = run(cli, {}, [](acto::app::Run&) { std::cout << "done\n"; return 0; });
  CHECK(ok.status == 0);
  CHECK(ok.out == "done\n");
  CHECK(run(cli, {}, [] { return 3; }).status == 3);

  const auto setup = run(cli, {}, [] { throw acto::error("box side 0 (µm) = -1 is out of range"); });
  CHECK(setup.status == 2);
  CHECK(setup.err == "prog: box side 0 (µm) = -1 is out of range\n");
  const auto usage = run(cli, {}, [](acto::app::Run& r) {
    r.begin_stepping();
    throw acto::app::usage_error("--a excludes --b");
  });
  CHECK(usage.status == 2);  // bad input whenever found
  const auto file = run(cli, {}, [] { fs::create_directories("/proc/version/x"); });  // filesystem_error
  CHECK(file.status == 2);
  CHECK_THAT(file.err, Catch::StartsWith("prog: ") && Catch::Contains("/proc/version/x"));
  const auto step = run(cli, {}, [](acto::app::Run& r) {
    std::cout << "partial";
    r.begin_stepping();
    throw acto::error("step 12: the solver did not converge");
  });
  CHECK(step.status == 1);
  CHECK(step.out == "partial");
  CHECK(step.err == "prog: step 12: the solver did not converge\n");
  CHECK(run(cli, {}, [](acto::app::Run& r) { r.begin_stepping(); throw 42; }).status == 1);
}

TEST_CASE("output checks refuse what cannot be written, naming the flag and the path", "[app]") {
  const auto dir = scratch("out") / "nested" / "run";
  acto::app::require_writable_directory("--out", dir);
  CHECK(fs::is_directory(dir));
  CHECK(fs::is_empty(dir));  // the probe file is gone
  const auto plain = dir / "plain.txt";
  std::ofstream(plain) << "x";
  CHECK_THROWS_WITH(acto::app::require_writable_directory("--out", plain / "sub"),
                    Catch::StartsWith("--out = " + (plain / "sub").string() + ": cannot create the directory"));
  CHECK_THROWS_WITH(acto::app::require_writable_directory("--out", plain), Catch::Contains("is not a directory"));
  CHECK_THROWS_AS(acto::app::require_writable_directory("--out", "/proc/acto"), acto::app::usage_error);

  acto::app::require_writable_file("--checkpoint", dir / "state.ckpt");
  CHECK_FALSE(fs::exists(dir / "state.ckpt"));  // nothing created
  acto::app::require_writable_file("--checkpoint", plain);  // an existing file is left as it was
  CHECK(fs::file_size(plain) == 1);
  CHECK_THROWS_WITH(acto::app::require_writable_file("--checkpoint", dir / "missing" / "state.ckpt"),
                    Catch::Contains("--checkpoint = ") && Catch::Contains(": no directory"));
  CHECK_THROWS_WITH(acto::app::require_writable_file("--checkpoint", dir), Catch::Contains("is a directory"));
  CHECK_THROWS_AS(acto::app::require_writable_file("--checkpoint", "/proc/acto.ckpt"), acto::app::usage_error);

  acto::app::require_empty_directory("--out", scratch("absent"), "pass --overwrite");
  CHECK_THROWS_WITH(acto::app::require_empty_directory("--out", dir, "pass --overwrite to replace its files"),
                    "--out = " + dir.string() + ": already holds files: pass --overwrite to replace its files");
}

TEST_CASE("Progress writes a line per update, no carriage return, outside a terminal", "[app]") {
  std::FILE* log = std::tmpfile();
  REQUIRE(log != nullptr);
  {
    acto::app::Progress progress(log);
    CHECK_FALSE(progress.terminal());
    progress.update("t = %5.2f s", 1.0);
    progress.update("t = %5.2f s", 2.5);
  }
  std::rewind(log);
  std::string text;
  for (int c = std::fgetc(log); c != EOF; c = std::fgetc(log)) text += static_cast<char>(c);
  std::fclose(log);
  CHECK(text == "t =  1.00 s\nt =  2.50 s\n");
}

}  // namespace app_support
