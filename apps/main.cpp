// hexloom: run CUBIT-style journal files headless.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "hexloom/core/error.hpp"
#include "hexloom/core/log.hpp"
#include "hexloom/core/parallel.hpp"
#include "hexloom/core/phases.hpp"
#include "hexloom/core/version.hpp"
#include "hexloom/journal/session.hpp"

namespace {

const char* kUsage =
    "usage: hexloom [options] [FILE.jou ...]\n"
    "       hexloom -c \"command; command; ...\"\n"
    "\n"
    "Runs CUBIT journal files (.jou) headless: geometry, meshing and Exodus II export.\n"
    "With no file and a terminal on stdin, starts an interactive prompt; with no file and\n"
    "piped input, runs stdin as a journal.\n"
    "\n"
    "options:\n"
    "  -c COMMANDS            run commands separated by ';'\n"
    "  --continue-on-error    keep going after a failing command (exit code is still 1)\n"
    "  -q, --quiet            print only warnings and errors\n"
    "  --echo                 print each command before running it\n"
    "  --threads N            use at most N threads (default: every core; the mesh is the same for any N)\n"
    "  --debug                also print the debug messages (iteration counts, the weave's steps)\n"
    "  --timing               print the time and peak memory of each meshing phase at the end\n"
    "  --list-commands        print the command reference (Markdown) and exit\n"
    "  --help, -h             this help\n"
    "  --version              print the version\n"
    "  -batch -nographics -nojournal -input FILE   accepted as in CUBIT\n"
    "\n"
    "Errors are printed as FILE:LINE: error: <message>; the exit code is 0 only if every command succeeded.\n";

/// Split `-c` text on ';' outside quotes.
std::string split_commands(const std::string& s) {
  std::string out;
  char quote = 0;
  for (char c : s) {
    if (quote) { if (c == quote) quote = 0; out += c; continue; }
    if (c == '"' || c == '\'') quote = c;
    out += (c == ';') ? '\n' : c;
  }
  return out;
}

int interactive(hexloom::journal::Session& s) {
  std::string line;
  int failures = 0;
  std::fprintf(stdout, "hexloom %s — type 'help' for commands, 'exit' to quit\n", hexloom::kVersion);
  for (;;) {
    std::fprintf(stdout, "hexloom> ");
    std::fflush(stdout);
    if (!std::getline(std::cin, line)) break;
    try {
      s.execute_line(line);
      if (s.exit_requested_) break;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      ++failures;
    }
  }
  return failures ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  using hexloom::journal::Session;
  std::vector<std::string> files;
  std::vector<std::string> commands;
  bool cont = false, echo = false, timing = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h" || a == "-help") { std::fputs(kUsage, stdout); return 0; }
    if (a == "--version" || a == "-version") { std::printf("hexloom %s\n", hexloom::kVersion); return 0; }
    if (a == "--list-commands") { std::fputs(hexloom::journal::command_reference_markdown().c_str(), stdout); return 0; }
    if (a == "--continue-on-error") { cont = true; continue; }
    if (a == "-q" || a == "--quiet") { hexloom::log::set_level(hexloom::log::Level::Warning); continue; }
    if (a == "--echo") { echo = true; continue; }
    if (a == "--timing") { timing = true; continue; }
    if (a == "--debug") { hexloom::log::set_level(hexloom::log::Level::Debug); continue; }
    if (a == "--threads") {
      char* end = nullptr;
      const long n = i + 1 < argc ? std::strtol(argv[i + 1], &end, 10) : 0;
      if (i + 1 >= argc || *end != '\0' || n < 1 || n > 1024) {
        std::fprintf(stderr, "hexloom: --threads needs a thread count from 1 to 1024\n");
        return 2;
      }
      hexloom::parallel::set_threads(static_cast<int>(n));
      ++i;
      continue;
    }
    if (a == "-batch" || a == "-nographics" || a == "-nojournal" || a == "-noecho") continue;
    if (a == "-c" || a == "-input") {
      if (i + 1 >= argc) { std::fprintf(stderr, "hexloom: %s needs an argument\n", a.c_str()); return 2; }
      if (a == "-c") commands.push_back(argv[++i]);
      else files.push_back(argv[++i]);
      continue;
    }
    if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "hexloom: unknown option '%s' (see --help)\n", a.c_str());
      return 2;
    }
    files.push_back(a);
  }
  Session s;
  s.continue_on_error = cont;
  s.echo = echo;
  int failures = 0;
  try {
    for (const auto& c : commands)
      if (!s.exit_requested_) failures += s.run_text(split_commands(c), "<command line>");
    for (const auto& f : files)
      if (!s.exit_requested_) failures += s.run_file(f);
    if (files.empty() && commands.empty() && !s.exit_requested_) {
      if (isatty(STDIN_FILENO)) return interactive(s);
      std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
      failures += s.run_text(text, "<stdin>");
    }
  } catch (const hexloom::journal::ReportedError&) {
    failures = failures ? failures : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    failures = failures ? failures : 1;
  }
  if (timing) std::fprintf(stderr, "%s", hexloom::phases::format_table().c_str());
  return failures ? 1 : 0;
}
