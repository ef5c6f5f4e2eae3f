// gaplan import-tracks: a window of a recorded pedestrian file as a scenario.

#include <cmath>

#include <fmt/format.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "data_lookup.hpp"
#include "gaplan/io/scenario_io.hpp"
#include "gaplan/io/pedestrian_io.hpp"
#include "gaplan/suite/crowds.hpp"

namespace gaplan::cli {
namespace {

// "SX,SY,GX,GY" -> start and goal.
void parseRobot(const std::string& text, Vec2& start, Vec2& goal) {
  double v[4];
  std::size_t pos = 0;
  for (int k = 0; k < 4; ++k) {
    const auto comma = text.find(',', pos);
    const bool last = k == 3;
    if ((comma == std::string::npos) != last)
      throw InputError(fmt::format("--robot {}: expected four numbers SX,SY,GX,GY", text));
    const std::string field = text.substr(pos, last ? std::string::npos : comma - pos);
    std::size_t used = 0;
    try {
      v[k] = std::stod(field, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (field.empty() || used != field.size() || !std::isfinite(v[k]))
      throw InputError(fmt::format("--robot {}: \"{}\" is not a number", text, field));
    pos = comma + 1;
  }
  start = {v[0], v[1]};
  goal = {v[2], v[3]};
}

}  // namespace

void addImportTracks(CLI::App& app, Action& action) {
  struct Opts {
    std::string file;
    double frame_seconds = 0.0;
    double frame_step = 10.0;
    double from = 0.0, to = 0.0;
    std::string robot;
    std::string data;
    std::string out;
  };
  auto o = std::make_shared<Opts>();
  auto* sub = app.add_subcommand(
      "import-tracks",
      "Turn a time window of a recorded pedestrian file (frame id x y) into a scenario");
  sub->add_option("file", o->file,
                  "Pedestrian file: a path, or a name in the --data folder (biwi_eth, ...)")
      ->required();
  auto* fs_opt =
      sub->add_option("--frame-seconds", o->frame_seconds,
                      "Seconds between annotated frames (default: known for the ETH / UCY files)");
  sub->add_option("--frame-step", o->frame_step,
                  "Frame numbers between annotated frames (default 10)");
  sub->add_option("--from", o->from, "Window start T0, s on the recording's clock")->required();
  sub->add_option("--to", o->to, "Window end T1 > T0, s")->required();
  sub->add_option("--robot", o->robot,
                  "Robot start and goal SX,SY,GX,GY (default: across the main flow, against it)");
  sub->add_option("--data", o->data,
                  "Folder of the pedestrian files (default: the install's or the source tree's "
                  "data/pedestrians)");
  sub->add_option("-o,--out", o->out, "Write the scenario here instead of printing it");
  sub->callback([o, fs_opt, &action] {
    const bool fs_given = fs_opt->count() > 0;
    action = namingInput(o->file, [o, fs_given] {
      const std::string path = pedestrianFile(o->file, o->data);
      if (!o->out.empty()) refuseClashes({{"file", path}}, {{"--out", o->out}});
      RecordingClock clock;
      if (fs_given) {
        clock.frame_seconds = o->frame_seconds;
      } else if (auto known = knownClock(path)) {
        clock = *known;
      } else {
        throw InputError(fmt::format("{}: unknown recording; give --frame-seconds", path));
      }
      clock.frame_step = o->frame_step;
      if (auto e = clock.validate(); !e.empty())
        throw InputError(fmt::format("--frame-seconds / --frame-step: {}", e));
      LoadedRecording loaded = loadRecording(path, clock);
      if (!loaded.recording) throw InputError(loaded.error);
      CrowdWindow w;
      w.from = o->from;
      w.to = o->to;
      if (!o->robot.empty()) {
        Vec2 s, g;
        parseRobot(o->robot, s, g);
        w.start = s;
        w.goal = g;
      }
      if (auto e = validateWindow(*loaded.recording, w); !e.empty())
        throw InputError(fmt::format("{}: {}", path, e));
      const Scenario s = crowdScenario(*loaded.recording, w);
      const std::string text = scenarioToJson(s) + "\n";
      // What it writes, `run` must read: the file reader's checks (validateScenario among
      // them) on the text itself, before any output.
      if (auto back = parseScenario(text, path); !back.error.empty()) throw InputError(back.error);
      if (o->out.empty())
        fmt::print("{}", text);
      else
        writeFileAtomically(o->out, text);
      return 0;
    });
  });
}

}  // namespace gaplan::cli
