// seadyn: the command-line program. Runs SEADYN decks like the original batch program.
//
//   seadyn check DECK        read and build DECK, print the interpreted input (IPRO echo)
//   seadyn run DECK --out DIR [--restart-dir OLD] [--csv] [--quiet]
//                            run DECK's subanalyses, write DIR/results.json and DIR/report.txt
//   seadyn plot DIR [--out PATH] [--format svg|png] [--what config,tension,history,sweep] ...
//                            figures from DIR/results.json
//   seadyn --help | --version
//
// Exit status: 0 success, 1 a subanalysis failed, 2 input errors (every message on
// stderr as file:line:col: error: ...).

#include <unistd.h>  // isatty

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include "seadyn/run/check.h"
#include "seadyn/run/echo.h"
#include "seadyn/run/plot.h"
#include "seadyn/run/report.h"
#include "seadyn/run/results.h"
#include "seadyn/run/session.h"

namespace {

constexpr const char* kUsage =
    "usage: seadyn COMMAND [ARGS]\n"
    "\n"
    "commands:\n"
    "  check DECK [--quiet]   read DECK (a SEADYN free-field deck), build each problem's model\n"
    "                         and print the interpreted input (the IPRO echo); --quiet prints\n"
    "                         only the diagnostics\n"
    "  run DECK --out DIR [--restart-dir OLD] [--csv] [--quiet]\n"
    "                         run DECK's subanalyses (DEAD, LIVE, TSSS, DYN, MODE, CHEK;\n"
    "                         END, NEW; SAVE, REST) and write DIR/results.json and\n"
    "                         DIR/report.txt (and DIR/modes.txt for MSOL MODEI2 < 0);\n"
    "                         restart files go to DIR/restartNN.sdr; REST reads the files\n"
    "                         of an earlier run from OLD (default DIR); --csv adds\n"
    "                         DIR/problemP/analysisA_TYPE/{nodes,elements,reactions}.csv;\n"
    "                         --quiet: no progress (else a line per subanalysis, and for\n"
    "                         DYN a bar on a terminal, a line per tenth of TMAX otherwise)\n"
    "  plot DIR [--out PATH] [--format svg|png] [--what KINDS] [--nodes N,..]\n"
    "       [--elements E,..] [--components x,y,z] [--problem P] [--analysis A]\n"
    "       [--by-element] [--frames N]\n"
    "                         figures from DIR/results.json (written by run): KINDS is a\n"
    "                         comma list of config (the cable at the output times, elevation\n"
    "                         and plan at one scale), tension (along the cable, by arc\n"
    "                         length; --by-element: by element order) and history (node\n"
    "                         coordinates and element tensions against time or load factor;\n"
    "                         default the node moving most and the most loaded element) and\n"
    "                         sweep (a LIVE heading sweep: line tensions at the bodies and\n"
    "                         the bodies' offsets against the heading); default all four.\n"
    "                         One figure per kind and analysis, to PATH (default DIR/plots/)\n"
    "                         as pP_aA_TYPE_KIND.svg; PATH may name the file when there is\n"
    "                         one figure. --format png needs rsvg-convert (librsvg2-bin).\n"
    "                         --frames N: at most N output times per figure (default 12)\n"
    "  help                   this text\n"
    "  version                the program version\n"
    "\n"
    "exit status: 0 ok, 1 a subanalysis failed, 2 input errors (messages on stderr as\n"
    "file:line:col: error: ...)\n";

int Check(const std::vector<std::string>& args) {
  std::string path;
  bool quiet = false;
  for (const std::string& a : args) {
    if (a == "--quiet" || a == "-q") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "seadyn check: unknown option '" << a << "'\n" << kUsage;
      return 2;
    } else if (path.empty()) {
      path = a;
    } else {
      std::cerr << "seadyn check: one deck at a time (got '" << path << "' and '" << a << "')\n";
      return 2;
    }
  }
  if (path.empty()) {
    std::cerr << "seadyn check: no deck given\n" << kUsage;
    return 2;
  }
  std::string text, why;
  if (!seadyn::run::ReadFile(path, &text, &why)) {
    std::cerr << "seadyn: error: " << why << "\n";
    return 2;
  }
  seadyn::deck::Diagnostics diags(path);
  const seadyn::run::CheckedDeck checked = seadyn::run::CheckDeck(text, &diags);
  std::cerr << diags.FormatAll();
  if (!quiet) std::cout << seadyn::run::EchoDeck(checked, path);
  if (diags.has_errors()) {
    std::cerr << path << ": " << diags.error_count() << " error(s)\n";
    return 2;
  }
  return 0;
}

/// Prints the diagnostics added to `diags` since `from`.
void PrintNew(const seadyn::deck::Diagnostics& diags, std::size_t from) {
  for (std::size_t i = from; i < diags.all().size(); ++i) {
    std::cerr << diags.Format(diags.all()[i]) << "\n";
  }
}

int Run(const std::vector<std::string>& args) {
  std::string path, out, restart_dir;
  bool quiet = false, csv = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--quiet" || a == "-q") {
      quiet = true;
    } else if (a == "--csv") {
      csv = true;
    } else if (a == "--out" || a == "-o" || a == "--restart-dir") {
      if (i + 1 >= args.size()) {
        std::cerr << "seadyn run: " << a << " needs a directory\n" << kUsage;
        return 2;
      }
      (a == "--restart-dir" ? restart_dir : out) = args[++i];
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "seadyn run: unknown option '" << a << "'\n" << kUsage;
      return 2;
    } else if (path.empty()) {
      path = a;
    } else {
      std::cerr << "seadyn run: one deck at a time (got '" << path << "' and '" << a << "')\n";
      return 2;
    }
  }
  if (path.empty()) {
    std::cerr << "seadyn run: no deck given\n" << kUsage;
    return 2;
  }
  if (out.empty()) {
    std::cerr << "seadyn run: no output directory given (--out DIR)\n" << kUsage;
    return 2;
  }
  std::string text, why;
  if (!seadyn::run::ReadFile(path, &text, &why)) {
    std::cerr << "seadyn: error: " << why << "\n";
    return 2;
  }
  seadyn::deck::Diagnostics diags(path);
  const seadyn::run::CheckedDeck checked = seadyn::run::CheckDeck(text, &diags);
  std::cerr << diags.FormatAll();
  if (diags.has_errors()) {
    std::cerr << path << ": " << diags.error_count() << " error(s); nothing run\n";
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out)) {
    std::cerr << "seadyn: error: cannot create the output directory '" << out << "'"
              << (ec ? ": " + ec.message() : std::string()) << "\n";
    return 2;
  }

  seadyn::run::SessionOptions options;
  options.deck_file = path;
  options.deck_text = text;
  options.output_dir = out;
  options.restart_dir = restart_dir;
  options.progress = quiet ? nullptr : &std::cerr;
  // A bar refreshed in place on a terminal, plain lines in a log or a pipe.
  options.progress_style =
      isatty(STDERR_FILENO) ? seadyn::run::ProgressStyle::kBar : seadyn::run::ProgressStyle::kLines;
  options.diags = &diags;
  const std::size_t before = diags.all().size();
  const int errors_before = diags.error_count();
  const seadyn::run::RunResult result = seadyn::run::RunSession(checked, options);
  PrintNew(diags, before);

  const std::filesystem::path dir(out);
  bool written = seadyn::run::WriteTextFile((dir / "results.json").string(),
                                            seadyn::run::ResultsJson(result), &why);
  if (written) {
    written = seadyn::run::WriteTextFile((dir / "report.txt").string(),
                                         seadyn::run::Report(checked, result, path), &why);
  }
  if (written && csv) {
    for (const seadyn::run::CsvFile& f : seadyn::run::CsvTables(result)) {
      if (!seadyn::run::WriteTextFile((dir / f.path).string(), f.text, &why)) {
        written = false;
        break;
      }
    }
  }
  if (!written) {
    std::cerr << "seadyn: error: " << why << "\n";
    return 2;
  }
  int failed = 0;
  for (const seadyn::run::ProblemResult& p : result.problems) {
    for (const seadyn::run::AnalysisResult& a : p.analyses) failed += a.failed() && !a.skipped;
    if (!p.run || (p.failed && p.analyses.empty())) ++failed;
  }
  if (!quiet) {
    std::cerr << "seadyn: wrote " << (dir / "results.json").string() << " and "
              << (dir / "report.txt").string() << (csv ? " and the CSV tables" : "") << "\n";
  }
  if (diags.error_count() > errors_before) {
    std::cerr << path << ": " << diags.error_count() - errors_before
              << " input error(s) found while running\n";
    return 2;
  }
  if (result.failed()) {
    std::cerr << path << ": " << failed << " failure(s): see " << (dir / "results.json").string()
              << "\n";
    return 1;
  }
  return 0;
}

/// "1,5,7" into numbers; false on anything else.
bool ParseList(const std::string& text, std::vector<int>* out) {
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    if (item.empty()) return false;
    int v = 0;
    const auto r = std::from_chars(item.data(), item.data() + item.size(), v);
    if (r.ec != std::errc() || r.ptr != item.data() + item.size()) return false;
    out->push_back(v);
    start = comma + 1;
  }
  return true;
}

std::vector<std::string> SplitComma(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    out.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int Plot(const std::vector<std::string>& args) {
  std::string dir, out, format = "svg";
  seadyn::run::PlotOptions options;
  auto bad = [](const std::string& msg) {
    std::cerr << "seadyn plot: " << msg << "\n" << kUsage;
    return 2;
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool takes = a == "--out" || a == "-o" || a == "--format" || a == "--what" ||
                       a == "--nodes" || a == "--elements" || a == "--components" ||
                       a == "--problem" || a == "--analysis" || a == "--frames";
    if (takes) {
      if (i + 1 >= args.size()) return bad(a + " needs a value");
      const std::string& v = args[++i];
      if (a == "--out" || a == "-o") {
        out = v;
      } else if (a == "--format") {
        if (v != "svg" && v != "png") return bad("--format is svg or png, not '" + v + "'");
        format = v;
      } else if (a == "--what") {
        for (const std::string& k : SplitComma(v)) {
          if (k == "config") {
            options.kinds.push_back(seadyn::run::PlotKind::kConfig);
          } else if (k == "tension") {
            options.kinds.push_back(seadyn::run::PlotKind::kTension);
          } else if (k == "history") {
            options.kinds.push_back(seadyn::run::PlotKind::kHistory);
          } else if (k == "sweep") {
            options.kinds.push_back(seadyn::run::PlotKind::kSweep);
          } else {
            return bad("--what: '" + k + "' is not config, tension, history or sweep");
          }
        }
      } else if (a == "--nodes" || a == "--elements") {
        if (!ParseList(v, a == "--nodes" ? &options.nodes : &options.elements)) {
          return bad(a + ": '" + v + "' is not a comma-separated list of numbers");
        }
      } else if (a == "--components") {
        for (const std::string& c : SplitComma(v)) {
          if (c == "x" || c == "X") {
            options.components.push_back(0);
          } else if (c == "y" || c == "Y") {
            options.components.push_back(1);
          } else if (c == "z" || c == "Z") {
            options.components.push_back(2);
          } else {
            return bad("--components: '" + c + "' is not x, y or z");
          }
        }
      } else {
        std::vector<int> n;
        if (!ParseList(v, &n) || n.size() != 1 || n[0] < 1) {
          return bad(a + ": '" + v + "' is not a positive number");
        }
        (a == "--problem"    ? options.problem
         : a == "--analysis" ? options.analysis
                             : options.max_frames) = n[0];
      }
    } else if (a == "--by-element") {
      options.tension_abscissa = seadyn::run::TensionAbscissa::kElementOrder;
    } else if (a == "--arc-length") {
      options.tension_abscissa = seadyn::run::TensionAbscissa::kArcLength;
    } else if (!a.empty() && a[0] == '-') {
      return bad("unknown option '" + a + "'");
    } else if (dir.empty()) {
      dir = a;
    } else {
      return bad("one results directory at a time (got '" + dir + "' and '" + a + "')");
    }
  }
  if (dir.empty()) return bad("no results directory given");
  std::string why;
  if (!options.IsValid(&why)) return bad(why);
  const std::filesystem::path results = std::filesystem::path(dir) / "results.json";
  std::string text;
  if (!seadyn::run::ReadFile(results.string(), &text, &why)) {
    std::cerr << "seadyn: error: " << why << "\n";
    return 2;
  }
  const auto figures = seadyn::run::PlotResults(text, options, &why);
  if (!figures) {
    std::cerr << "seadyn plot: " << results.string() << ": " << why << "\n";
    return 2;
  }
  // PATH names the file when it ends in .svg/.png and there is one figure.
  std::filesystem::path target =
      out.empty() ? std::filesystem::path(dir) / "plots" : std::filesystem::path(out);
  const std::string ext = target.extension().string();
  const bool file_target = ext == ".svg" || ext == ".png";
  if (file_target && figures->size() != 1) {
    return bad("--out " + out + " names one file, but there are " +
               std::to_string(figures->size()) +
               " figures: give a directory, or select one with --what, --problem, --analysis");
  }
  if (file_target) format = ext.substr(1);
  for (const seadyn::run::Figure& f : *figures) {
    const std::filesystem::path path = file_target ? target : target / (f.name + "." + format);
    std::filesystem::path svg_path = path;
    if (format == "png") svg_path.replace_extension(".svg.tmp");
    if (!seadyn::run::WriteTextFile(svg_path.string(), f.svg, &why)) {
      std::cerr << "seadyn: error: " << why << "\n";
      return 2;
    }
    if (format == "png") {
      const std::string cmd = "rsvg-convert -f png -o " + Quote(path.string()) + " " +
                              Quote(svg_path.string()) + " 2>/dev/null";
      const int rc = std::system(cmd.c_str());
      std::error_code ec;
      std::filesystem::remove(svg_path, ec);
      if (rc != 0) {
        std::cerr << "seadyn: error: cannot write " << path.string()
                  << ": PNG output needs rsvg-convert (Debian package librsvg2-bin) on the "
                     "PATH; --format svg needs nothing\n";
        return 2;
      }
    }
    std::cout << path.string() << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string cmd = args.front();
  args.erase(args.begin());
  if (cmd == "check") return Check(args);
  if (cmd == "run") return Run(args);
  if (cmd == "plot") return Plot(args);
  if (cmd == "help" || cmd == "--help" || cmd == "-h") {
    std::cout << kUsage;
    return 0;
  }
  if (cmd == "version" || cmd == "--version") {
    std::cout << "seadyn 0.1.0\n";
    return 0;
  }
  std::cerr << "seadyn: unknown command '" << cmd << "'\n" << kUsage;
  return 2;
}
