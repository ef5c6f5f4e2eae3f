// gaplan bench: every planner on the same scenarios of a suite; gaplan merge: shards into one.

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gaplan/io/bench_io.hpp"
#include "gaplan/render/charts.hpp"
#include "gaplan/suite/harness.hpp"
#include "gaplan/suite/crowds.hpp"
#include "gaplan/suite/table1.hpp"
#include "crowd_data.hpp"
#include "progress.hpp"

#include <cctype>
#include <filesystem>

namespace gaplan::cli {
namespace {

// The paper's Table 1, printed beside ours.
struct PaperRow {
  int obstacles;
  Stat steps, collisions;
};
constexpr PaperRow kPaper[] = {{20, {89, 95, 91.2, 1.69}, {0, 0, 0.0, 0.00}},
                               {80, {97, 187, 120.4, 25.67}, {0, 1, 0.2, 0.42}},
                               {200, {143, 301, 211.3, 53.49}, {1, 18, 9.1, 5.63}}};

std::string statText(const Stat& s, int prec) {
  return fmt::format("{:>7.{}f} {:>7.{}f} {:>7.2f} {:>7.2f}", s.best, prec, s.worst, prec, s.avg, s.std);
}

void printTable(const BenchResult& b) {
  fmt::print("suite {}  seed {}  runs {}  (collisions = contact episodes per run; steps of a run that "
             "misses the goal count as max_steps)\n",
             b.suite, b.seed, b.runs);
  const std::string head = fmt::format(
      "{:<14} {:>7} | {:>7} {:>7} {:>7} {:>7} | {:>7} {:>7} {:>7} {:>7} | {:>7} | {:>8} {:>8}", "row", "density",
      "best", "worst", "avg", "std", "best", "worst", "avg", "std", "reached", "ms med", "ms p99");
  auto block = [&](const std::string& title) {
    fmt::print("\n{}\n{:<22} | {:^31} | {:^31} |\n{}\n", title, "", "steps", "collisions", head);
  };
  if (b.suite == "table1") {
    block("paper (Koryakovskiy et al., Table 1)");
    for (const auto& r : kPaper)
      fmt::print("{:<14} {:>7.2f} | {} | {} | {:>7} | {:>8} {:>8}\n", r.obstacles, table1Density(r.obstacles),
                 statText(r.steps, 0), statText(r.collisions, 0), "-", "-", "-");
  }
  for (const auto& p : b.planners) {
    block("planner " + p.name + (p.name == "oracle" ? " (knows the future; slow by design)" : ""));
    for (const auto& r : p.rows) {
      const Timing t = r.planMs();
      fmt::print("{:<14} {:>7.2f} | {} | {} | {:>3}/{:<3} | {:>8.3f} {:>8.3f}\n", r.label, r.density,
                 statText(r.steps(), 0), statText(r.collisions(), 0), r.reached(), r.runs.size(), t.median, t.p99);
    }
  }
}

}  // namespace

void addBench(CLI::App& app, Action& action) {
  struct Opts {
    std::string suite = "table1";
    std::string data;
    int runs = 30;
    std::uint64_t seed = 1;
    std::string planners = "ga";
    int jobs = 1;
    std::string json;
    std::string shard;
    std::vector<int> rows{20, 80, 200};
    bool quiet = false;
    bool convergence = false;
    std::string convergence_svg;
    std::string convergence_row;
    std::string svg_dir;
    ResourceBudget budget;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand("bench", "Run planners on a suite and print the paper's table");
  sub->add_option("--suite", o->suite, "Suite: table1 (the paper's) or crowds (ETH/UCY recordings)")
      ->check(CLI::IsMember({"table1", "crowds"}));
  sub->add_option("--data", o->data, "Folder of the pedestrian recordings (default: shared/data found upwards)");
  sub->add_option("--runs", o->runs, "Runs per row")->check(CLI::Range(1, 1000000));
  sub->add_option("--seed", o->seed, "Suite seed");
  sub->add_option("--planner", o->planners,
                  "Comma-separated planners; a variant adds parameters: ga:warm_start=false:population=20");
  sub->add_option("--jobs", o->jobs, "Scenarios run in parallel (results do not depend on it)")
      ->check(CLI::Range(1, 256));
  sub->add_option("--json", o->json, "Write the result (with every run) to this file");
  sub->add_option("--shard", o->shard, "K/M: run every M-th run starting at K (merge shards with gaplan merge)");
  sub->add_option("--rows", o->rows, "table1 rows (obstacle counts)")->delimiter(',');
  sub->add_flag("--convergence", o->convergence, "Also print the GA's min and mean cost per generation");
  sub->add_flag("--quiet", o->quiet, "No progress output");
  sub->add_option("--convergence-svg", o->convergence_svg,
                  "Write the paper's Figure 2 (min and mean GA cost per generation, averaged over the cycles of "
                  "a row) for the first planner that has generations");
  sub->add_option("--convergence-row", o->convergence_row, "With --convergence-svg: the row (default: the first)");
  sub->add_option("--svg", o->svg_dir,
                  "Write pictures to this folder: <suite>.svg (planners per row: steps, collisions, planning "
                  "time) and <suite>-convergence-<planner>-<row>.svg");
  addBudgetOptions(*sub, o->budget);
  sub->callback([o, &action] {
    action = [o] {
      BenchOptions opt;
      opt.budget = o->budget;
      opt.runs = o->runs;
      opt.jobs = o->jobs;
      if (!o->shard.empty()) {
        int k = -1, m = -1;
        char slash = 0;
        std::istringstream in(o->shard);
        if (!(in >> k >> slash >> m) || slash != '/' || !in.eof() || m < 1 || k < 0 || k >= m)
          throw InputError(fmt::format("--shard {}: expected K/M with 0 <= K < M", o->shard));
        opt.shard_index = k;
        opt.shard_count = m;
      }
      std::vector<PlannerVariant> planners;
      std::stringstream list(o->planners);
      for (std::string item; std::getline(list, item, ',');) {
        PlannerVariant v;
        if (auto e = parsePlannerVariant(item, v); !e.empty()) throw InputError("--planner: " + e);
        planners.push_back(v);
      }
      if (planners.empty()) throw InputError("--planner: no planner given");
      for (std::size_t a = 0; a < planners.size(); ++a)
        for (std::size_t b = a + 1; b < planners.size(); ++b)
          if (planners[a].label == planners[b].label)
            throw InputError(fmt::format("--planner: \"{}\" is given twice", planners[a].label));
      for (int n : o->rows)
        if (n < 0 || n > 1000000) throw InputError(fmt::format("--rows: {} is out of range", n));
      SuiteDef suite;
      if (o->suite == "crowds") {
        auto crowds = std::make_shared<LoadedCrowds>(loadCrowds(pedestrianDataDir(o->data)));
        if (!crowds->error.empty()) throw InputError(crowds->error);
        suite.name = "crowds";
        suite.seed = o->seed;
        for (const auto& r : crowds->recordings) suite.rows.push_back({r.name, 0, 0.0});
        // Windows depend on the run index only; the seed does not change them.
        suite.make = [crowds](std::size_t row, int run) { return crowdsRunScenario(crowds->recordings[row], run); };
      } else {
        suite = table1Suite(o->seed, o->rows);
      }
      // Outputs are checked and opened before the runs, so a bad path costs no time.
      std::vector<NamedPath> outputs;
      if (!o->json.empty()) outputs.push_back({"--json", o->json});
      if (!o->convergence_svg.empty()) outputs.push_back({"--convergence-svg", o->convergence_svg});
      if (!o->svg_dir.empty())
        outputs.push_back({"--svg", (std::filesystem::path(o->svg_dir) / (suite.name + ".svg")).string()});
      refuseClashes({}, outputs);
      std::unique_ptr<AtomicFile> json_out, conv_out;
      if (!o->json.empty()) json_out = std::make_unique<AtomicFile>(o->json);
      if (!o->convergence_svg.empty()) conv_out = std::make_unique<AtomicFile>(o->convergence_svg);
      if (!o->svg_dir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(o->svg_dir, ec);
        if (ec || !std::filesystem::is_directory(o->svg_dir))
          throw InputError(fmt::format("--svg {}: cannot make the folder", o->svg_dir));
      }
      int runs_here = 0;  // runs of one row in this shard
      for (int r = opt.shard_index; r < opt.runs; r += opt.shard_count) ++runs_here;
      Progress progress(static_cast<long long>(runs_here) * static_cast<long long>(suite.rows.size()) *
                            static_cast<long long>(planners.size()),
                        !o->quiet);
      opt.on_run_done = [&progress] { progress.tick(); };
      BenchResult result;
      if (auto e = runBench(suite, planners, opt, result); !e.empty())
        throw InputError(e.find(" budget of ") != std::string::npos ? e + budgetHint(e) : e);
      progress.finish();
      printTable(result);
      if (o->convergence) {
        for (const auto& p : result.planners) {
          for (const auto& r : p.rows) {
            const auto c = r.convergence();
            if (c.empty()) continue;
            fmt::print("\nconvergence {} row {} (generation: min mean, averaged over cycles and runs)\n", p.name, r.label);
            for (std::size_t g = 0; g < c.size(); ++g) fmt::print("{:>3} {:>12.3f} {:>12.3f}\n", g, c[g].min, c[g].mean);
          }
        }
      }
      if (!o->convergence_svg.empty()) {
        const RowResult* row = nullptr;
        const PlannerResult* planner = nullptr;
        for (const auto& p : result.planners) {
          for (const auto& r : p.rows) {
            if (r.convergence().empty()) break;  // a planner without generations
            if (o->convergence_row.empty() || r.label == o->convergence_row) {
              row = &r;
              break;
            }
          }
          if (row) {
            planner = &p;
            break;
          }
        }
        if (!row)
          throw InputError(o->convergence_row.empty()
                               ? std::string("--convergence-svg: no planner in the run has generations (a GA)")
                               : "--convergence-svg: no GA row \"" + o->convergence_row + "\"");
        conv_out->write(convergenceSvg(row->convergence(),
                                       fmt::format("{} row {}, planner {}: min and mean cost per generation",
                                                   result.suite, row->label, planner->name)));
      }
      if (json_out) json_out->write(benchToJson(result) + "\n");
      for (auto* f : {json_out.get(), conv_out.get()})
        if (f) f->commit();
      if (!o->svg_dir.empty()) {
        const std::filesystem::path dir(o->svg_dir);
        writeFileAtomically((dir / (result.suite + ".svg")).string(), benchSvg(result));
        for (const auto& p : result.planners) {
          for (const auto& r : p.rows) {
            const auto c = r.convergence();
            if (c.empty()) continue;
            std::string safe = p.name;  // variants hold ':' and '='
            for (char& ch : safe)
              if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '_';
            writeFileAtomically((dir / fmt::format("{}-convergence-{}-{}.svg", result.suite, safe, r.label)).string(),
                                convergenceSvg(c, fmt::format("convergence: {} row {}, planner {}", result.suite,
                                                              r.label, p.name)));
          }
        }
      }
      return 0;
    };
  });
}

void addMerge(CLI::App& app, Action& action) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto* sub = app.add_subcommand("merge", "Combine bench shards (--shard K/M) into one result on stdout");
  sub->add_option("files", *files, "Bench JSON files")->required();
  sub->callback([files, &action] {
    action = [files] {
      LoadedBench merged = mergeBenchFiles(*files);
      if (!merged.error.empty()) throw InputError(merged.error);
      fmt::print("{}\n", benchToJson(merged.bench));
      return 0;
    };
  });
}

}  // namespace gaplan::cli
