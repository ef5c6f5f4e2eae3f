// The ROS map reader on tiny maps written here: each threshold rule, negate, the
// modes, the row flip, the origin, PNG channels, and every refusal by its message.

#include <gtest/gtest.h>
#include <stb_image.h>
#include <stb_image_write.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "gaplan/io/map_io.hpp"
#include "gaplan/io/scenario_io.hpp"

namespace gaplan {
namespace {

namespace fs = std::filesystem;

// A fresh folder under $TMPDIR, removed afterwards.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "gaplan-map-test-XXXXXX").string();
    path = ::mkdtemp(t.data()) ? fs::path(t) : fs::path();
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return (path / name).string();
  }
};

std::string yaml(const std::string& extra, const std::string& image = "m.pgm") {
  return "image: " + image + "\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\n" + extra;
}
const std::string kDefaults = "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

// 0: free, 1: occupied, -1: unknown (which the grid stores as occupied), read from the
// stats of a map of one row.
struct Row {
  std::vector<std::uint8_t> occupied;
  std::int64_t occ = 0, fr = 0, unk = 0;
};
Row loadRow(const TempDir& d, const std::string& pgm, const std::string& header) {
  d.write("m.pgm", pgm);
  const LoadedMap m = loadRosMap(d.write("m.yaml", header));
  EXPECT_TRUE(m.grid) << m.error;
  if (!m.grid) return {};
  return {m.grid->occupied, m.occupied, m.free, m.unknown};
}

TEST(MapIo, TrinaryThresholdsAsMapServer) {
  TempDir d;
  // p = (255 - v) / 255: v 0 -> 1 (occupied), 89 -> 0.651 (> 0.65: occupied), 90 -> 0.647
  // (unknown), 205 -> 0.19608 (> 0.196: unknown; map_saver's unknown grey), 206 -> 0.19216
  // (< 0.196: free), 254 -> 0.0039 (free).
  const Row r = loadRow(d, "P2\n6 1\n255\n0 89 90 205 206 254\n", yaml(kDefaults));
  EXPECT_EQ(r.occupied, (std::vector<std::uint8_t>{1, 1, 1, 1, 0, 0}));
  EXPECT_EQ(r.occ, 2);
  EXPECT_EQ(r.unk, 2);
  EXPECT_EQ(r.fr, 2);
}

TEST(MapIo, ThresholdsAreStrict) {
  TempDir d;
  // v = 51: p = 204 / 255 = 0.8 exactly in double? (255 - 51) / 255.0 = 0.8 (rounded the same
  // as the literal 0.8); p > 0.8 is false, p < 0.8 is false: unknown. v = 0: p = 1 > 0.8.
  const Row r = loadRow(d, "P2\n2 1\n255\n51 0\n",
                        yaml("negate: 0\noccupied_thresh: 0.8\nfree_thresh: 0.8\n"));
  EXPECT_EQ(r.unk, 1);
  EXPECT_EQ(r.occ, 1);
  EXPECT_EQ(r.fr, 0);
}

TEST(MapIo, NegateSwapsBlackAndWhite) {
  TempDir d;
  // negate: p = v / 255: 0 -> 0 (free), 255 -> 1 (occupied), 100 -> 0.392 (unknown).
  const Row r = loadRow(d, "P2\n3 1\n255\n0 255 100\n",
                        yaml("negate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  EXPECT_EQ(r.occupied, (std::vector<std::uint8_t>{0, 1, 1}));
  EXPECT_EQ(r.fr, 1);
  EXPECT_EQ(r.occ, 1);
  EXPECT_EQ(r.unk, 1);
  // Nav2 spells it as a boolean.
  const Row b = loadRow(d, "P2\n3 1\n255\n0 255 100\n",
                        yaml("negate: true\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  EXPECT_EQ(b.occupied, r.occupied);
}

TEST(MapIo, RawModeReadsPerCent) {
  TempDir d;
  // raw: the value is the occupancy in per cent; free below 100 x 0.196 = 19.6.
  const Row r = loadRow(d, "P2\n5 1\n255\n0 19 20 100 255\n", yaml(kDefaults + "mode: raw\n"));
  EXPECT_EQ(r.occupied, (std::vector<std::uint8_t>{0, 0, 1, 1, 1}));
  EXPECT_EQ(r.fr, 2);
  EXPECT_EQ(r.occ, 2);  // 20 and 100
  EXPECT_EQ(r.unk, 1);  // 255
}

TEST(MapIo, RowsFlipAndOriginPlacesCells) {
  TempDir d;
  // Image (top row first):  0 254 254     the grid's row 1 (top):    1 0 0
  //                       254 254   0     the grid's row 0 (bottom): 0 0 1
  d.write("m.pgm", "P2\n3 2\n255\n0 254 254\n254 254 0\n");
  const LoadedMap m = loadRosMap(d.write("m.yaml", yaml(kDefaults)));
  ASSERT_TRUE(m.grid) << m.error;
  const OccupancyGrid& g = *m.grid;
  EXPECT_EQ(g.width, 3);
  EXPECT_EQ(g.height, 2);
  EXPECT_TRUE(g.at(0, 1));
  EXPECT_FALSE(g.at(1, 1));
  EXPECT_TRUE(g.at(2, 0));
  EXPECT_FALSE(g.at(0, 0));
  EXPECT_EQ(g.resolution, 0.5);
  EXPECT_EQ(g.origin, (Vec2{-1.0, 2.0}));
  // Cell (2, 0) is [-1 + 2 x 0.5, -1 + 3 x 0.5] x [2, 2.5] = [0, 0.5] x [2, 2.5].
  EXPECT_EQ(g.cellMin(2, 0), (Vec2{0.0, 2.0}));
  StaticMap sm;
  sm.grid = g;
  EXPECT_DOUBLE_EQ(sm.distance({0.25, 1.0}, 10), 1.0);   // below the cell [0, 0.5] x [2, 2.5]
  EXPECT_DOUBLE_EQ(sm.distance({0.25, 2.25}, 10), 0.0);  // inside it
}

TEST(MapIo, BinaryPgmAndOtherMaxvals) {
  TempDir d;
  // P5, maxval 15: 15 -> 255 (free), 0 -> 0 (occupied), 8 -> (8 x 255 + 7) / 15 = 136 -> p 0.467
  // (unknown).
  const std::string pgm = std::string("P5\n# a comment\n3 1\n15\n") + '\x0f' + '\x00' + '\x08';
  const Row r = loadRow(d, pgm, yaml(kDefaults));
  EXPECT_EQ(r.occupied, (std::vector<std::uint8_t>{0, 1, 1}));
  EXPECT_EQ(r.fr, 1);
  EXPECT_EQ(r.occ, 1);
  EXPECT_EQ(r.unk, 1);
}

TEST(MapIo, SixteenBitPgm) {
  TempDir d;
  // maxval 65535, big-endian: 65535 -> 255 (free), 0 -> 0 (occupied), 32768 -> 128 (p 0.498,
  // unknown).
  const std::string pgm =
      std::string("P5\n3 1\n65535\n") + "\xff\xff" + std::string(2, '\0') + "\x80" + '\0';
  const Row r = loadRow(d, pgm, yaml(kDefaults));
  EXPECT_EQ(r.occupied, (std::vector<std::uint8_t>{0, 1, 1}));
  EXPECT_EQ(r.unk, 1);
}

TEST(MapIo, PictureShowsTheThreeStatesTopRowFirst) {
  TempDir d;
  // Image rows (top first): 0 254 / 205 254: occupied, free / unknown, free.
  d.write("m.pgm", "P2\n2 2\n255\n0 254\n205 254\n");
  const LoadedMap m = loadRosMap(d.write("m.yaml", yaml(kDefaults)), true);
  ASSERT_TRUE(m.grid) << m.error;
  const std::string png = mapPicturePng(m, 3);
  int w = 0, h = 0, c = 0;
  unsigned char* px = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                                            static_cast<int>(png.size()), &w, &h, &c, 1);
  ASSERT_NE(px, nullptr);
  EXPECT_EQ(w, 6);
  EXPECT_EQ(h, 6);
  EXPECT_EQ(px[0], 0);            // top left: occupied
  EXPECT_EQ(px[2 * 6 + 5], 255);  // top right, its last pixel row: free
  EXPECT_EQ(px[3 * 6 + 0], 160);  // bottom left: unknown
  EXPECT_EQ(px[5 * 6 + 5], 255);
  stbi_image_free(px);
}

TEST(MapIo, PngChannelsAveragedAsMapServer) {
  TempDir d;
  // RGB: (255, 0, 0) averages 85 -> p 0.667 (occupied); (255, 255, 0) 170 -> 0.333 (unknown);
  // (255, 255, 255) -> free.
  const unsigned char rgb[] = {255, 0, 0, 255, 255, 0, 255, 255, 255};
  ASSERT_TRUE(stbi_write_png((d.path / "m.png").c_str(), 3, 1, 3, rgb, 9));
  LoadedMap m = loadRosMap(d.write("m.yaml", yaml(kDefaults, "m.png")));
  ASSERT_TRUE(m.grid) << m.error;
  EXPECT_EQ(m.grid->occupied, (std::vector<std::uint8_t>{1, 1, 0}));
  EXPECT_EQ(m.occupied, 1);
  EXPECT_EQ(m.unknown, 1);
  // Grey + alpha: trinary averages alpha in, scale leaves it out. (254, a 255): 254.5 -> free
  // in both; (254, a 0): trinary 127 -> p 0.502, unknown; scale 254 -> free.
  const unsigned char ga[] = {254, 255, 254, 0};
  ASSERT_TRUE(stbi_write_png((d.path / "a.png").c_str(), 2, 1, 2, ga, 4));
  m = loadRosMap(d.write("a.yaml", yaml(kDefaults, "a.png")));
  ASSERT_TRUE(m.grid) << m.error;
  EXPECT_EQ(m.grid->occupied, (std::vector<std::uint8_t>{0, 1}));
  m = loadRosMap(d.write("s.yaml", yaml(kDefaults + "mode: scale\n", "a.png")));
  ASSERT_TRUE(m.grid) << m.error;
  EXPECT_EQ(m.grid->occupied, (std::vector<std::uint8_t>{0, 0}));
}

TEST(MapIo, ImagePathIsRelativeToTheYaml) {
  TempDir d;
  fs::create_directories(d.path / "maps" / "img");
  d.write("maps/img/m.pgm", "P2\n1 1\n255\n0\n");
  const LoadedMap m = loadRosMap(d.write("maps/m.yaml", yaml(kDefaults, "img/m.pgm")));
  ASSERT_TRUE(m.grid) << m.error;
  EXPECT_EQ(m.occupied, 1);
}

TEST(MapIo, WrittenMapsReadBackToTheSameGrid) {
  TempDir d;
  OccupancyGrid g;
  g.origin = {-3.25, 0.1};
  g.resolution = 0.15;
  g.width = 5;
  g.height = 3;
  g.occupied = {1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 1, 1, 1, 0, 1};
  d.write("w.pgm", occupancyPgm(g));
  const LoadedMap m = loadRosMap(d.write("w.yaml", rosMapYaml(g, "w.pgm")));
  ASSERT_TRUE(m.grid) << m.error;
  EXPECT_EQ(m.grid->occupied, g.occupied);
  EXPECT_EQ(m.grid->origin, g.origin);
  EXPECT_EQ(m.grid->resolution, g.resolution);
  EXPECT_EQ(m.unknown, 0);
}

// The message of a map that must not load, or "" when it loads.
std::string mapError(const TempDir& d, const std::string& pgm, const std::string& header) {
  if (!pgm.empty()) d.write("m.pgm", pgm);
  const LoadedMap m = loadRosMap(d.write("m.yaml", header));
  EXPECT_EQ(m.grid.has_value(), m.error.empty());
  return m.error;
}

TEST(MapIo, BadMapsNameTheFileAndTheKey) {
  TempDir d;
  const std::string ok = "P2\n1 1\n255\n0\n";
  const std::string y = (d.path / "m.yaml").string(), p = (d.path / "m.pgm").string();
  fs::remove(d.path / "m.pgm");
  EXPECT_EQ(mapError(d, "", yaml(kDefaults, "nosuch.pgm")),
            y + ": image: " + (d.path / "nosuch.pgm").string() + ": cannot read: no such file");
  EXPECT_EQ(mapError(d, ok, "image: m.pgm\n"), y + ": resolution: missing");
  EXPECT_EQ(mapError(d, ok, "[1, 2]"),
            y + ": /: must be a YAML mapping with image, resolution, origin, ...");
  EXPECT_EQ(mapError(d, ok, "image: m.pgm\nresolution: [0"),
            y + ": /: not valid YAML: line 2, column 1: end of sequence flow not found");
  EXPECT_EQ(mapError(d, ok, "image: m.pgm\nresolution: 0\n"),
            y + ": resolution: must be > 0 (got 0)");
  EXPECT_EQ(mapError(d, ok, "image: m.pgm\nresolution: fine\n"),
            y + ": resolution: must be a number, not \"fine\"");
  EXPECT_EQ(mapError(d, ok, "image: m.pgm\nresolution: 1\norigin: [0, 0]\n"),
            y + ": origin: must be [x, y, yaw]");
  EXPECT_EQ(mapError(d, ok, "image: m.pgm\nresolution: 1\norigin: [0, 0, 0.5]\n"),
            y + ": origin/2: yaw must be 0 (got 0.5): gaplan does not rotate maps");
  EXPECT_EQ(mapError(d, ok, yaml("negate: 2\n")), y + ": negate: must be 0 or 1 (or false, true)");
  EXPECT_EQ(mapError(d, ok, yaml("negate: 0\noccupied_thresh: 0.65\n")),
            y + ": free_thresh: missing");
  EXPECT_EQ(mapError(d, ok, yaml("negate: 0\noccupied_thresh: 0.2\nfree_thresh: 0.6\n")),
            y + ": free_thresh: must be <= occupied_thresh (0.6 > 0.2)");
  EXPECT_EQ(mapError(d, ok, yaml("negate: 0\noccupied_thresh: 1.5\nfree_thresh: 0.6\n")),
            y + ": occupied_thresh: must be in [0, 1] (got 1.5)");
  EXPECT_EQ(mapError(d, ok, yaml(kDefaults + "mode: fancy\n")),
            y + ": mode: must be trinary, scale or raw");
  EXPECT_EQ(mapError(d, "P2\n2 x\n255\n", yaml(kDefaults)),
            p + ": header: bad PGM header: expected width, height and maxval");
  EXPECT_EQ(mapError(d, "GIF89a....", yaml(kDefaults)),
            p + ": header: not a PGM (P2, P5) or PNG image");
  EXPECT_EQ(mapError(d, "P5\n100000 100000\n255\n", yaml(kDefaults)),
            p + ": header: 100000 x 100000 pixels is more than the limit of 33554432 cells");
  EXPECT_EQ(mapError(d, "P5\n4 4\n255\nabc", yaml(kDefaults)),
            p + ": pixels: has 3 bytes of pixels, the header gives 16");
  EXPECT_EQ(mapError(d, "P2\n2 1\n255\n7\n", yaml(kDefaults)),
            p + ": pixels: has 1 of the 2 pixel values its header gives");
  EXPECT_EQ(mapError(d, "P2\n1 1\n100\n101\n", yaml(kDefaults)),
            p + ": pixels: a pixel value is above maxval 100");
  EXPECT_EQ(mapError(d, "P2\n0 1\n255\n", yaml(kDefaults)), p + ": header: has no pixels (0 x 1)");
}

// ---------------------------------------------------------------- in scenarios

std::string scenarioText(const std::string& statics,
                         const std::string& robot = R"("start": [3, 1], "goal": [9, 9])") {
  return R"({"format": "gaplan-scenario/1", "world": {"min": [0, 0], "max": [10, 10]}, "robot": {"radius": 0.2, )" +
         robot + "}" + (statics.empty() ? "" : ", " + statics) + "}";
}

TEST(ScenarioStatics, MapAndPolygonsLoadAndRoundTrip) {
  TempDir d;
  fs::create_directories(d.path / "maps");
  // A 4 x 2 map of 1 m cells at (3, 4): the occupied cell is the image's top-left one,
  // the grid's (0, 1), the square [3, 4] x [5, 6].
  d.write("maps/m.pgm", "P2\n4 2\n255\n0 254 254 254\n254 254 254 254\n");
  d.write("maps/m.yaml", "image: m.pgm\nresolution: 1\norigin: [3, 4, 0]\n" + kDefaults);
  const std::string text = scenarioText(
      R"("static_map": "maps/m.yaml", "static_polygons": [[[6, 1], [8, 1], [7, 2.5]]])");
  const std::string file = d.write("s.json", text);
  const LoadedScenario l = loadScenario(file);
  ASSERT_TRUE(l.scenario) << l.error;
  const Scenario& s = *l.scenario;
  ASSERT_TRUE(s.world.hasStatics());
  EXPECT_EQ(s.static_map, "maps/m.yaml");
  EXPECT_EQ(s.world.statics->grid.width, 4);
  EXPECT_TRUE(s.world.statics->grid.at(0, 1));
  EXPECT_DOUBLE_EQ(s.world.statics->distance({3.5, 7.0}, 10), 1.0);  // above [3, 4] x [5, 6]
  ASSERT_EQ(s.world.statics->polygons.size(), 1u);
  EXPECT_DOUBLE_EQ(s.world.statics->distance({7.0, 0.5}, 10), 0.5);  // below the triangle's base
  // Written back and read from the same folder: the same text.
  const std::string again = scenarioToJson(s);
  const LoadedScenario l2 = parseScenario(again, file);
  ASSERT_TRUE(l2.scenario) << l2.error;
  EXPECT_EQ(scenarioToJson(*l2.scenario), again);
  EXPECT_EQ(l2.scenario->world.statics->grid.occupied, s.world.statics->grid.occupied);
  // A file without the keys has no statics, and writes none.
  const LoadedScenario plain = parseScenario(scenarioText(""), "p.json");
  ASSERT_TRUE(plain.scenario) << plain.error;
  EXPECT_FALSE(plain.scenario->world.statics);
  EXPECT_EQ(scenarioToJson(*plain.scenario).find("static"), std::string::npos);
}

TEST(ScenarioStatics, AGeneratedGridNeedsAFileToBeWritten) {
  Scenario s;
  auto m = std::make_shared<StaticMap>();
  m->grid.resolution = 1;
  m->grid.width = m->grid.height = 1;
  m->grid.occupied = {1};
  s.world.statics = m;
  EXPECT_THROW(scenarioToJson(s), std::invalid_argument);
}

std::string scenarioError(const TempDir& d, const std::string& statics,
                          const std::string& robot = R"("start": [3, 1], "goal": [9, 9])") {
  const LoadedScenario l =
      parseScenario(scenarioText(statics, robot), (d.path / "s.json").string());
  EXPECT_EQ(l.scenario.has_value(), l.error.empty());
  const std::string prefix = (d.path / "s.json").string() + ": ";
  return l.error.rfind(prefix, 0) == 0 ? l.error.substr(prefix.size()) : l.error;
}

TEST(ScenarioStatics, BadStaticsNameThePointer) {
  TempDir d;
  d.write("m.pgm", "P2\n2 2\n255\n0 254\n254 254\n");  // occupied: [0, 1] x [1, 2] at origin 0
  d.write("ok.yaml", "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\n" + kDefaults);
  d.write("big.yaml", "image: m.pgm\nresolution: 20.5\norigin: [0, 0, 0]\n" + kDefaults);
  d.write("far.yaml", "image: m.pgm\nresolution: 1\norigin: [10, 0, 0]\n" + kDefaults);
  d.write("bad.yaml", "image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\n" + kDefaults);
  EXPECT_EQ(scenarioError(d, R"("static_map": "ok.yaml")"), "");
  EXPECT_EQ(
      scenarioError(d, R"("static_map": "bad.yaml")"),
      "/static_map: " + (d.path / "bad.yaml").string() + ": resolution: must be > 0 (got -1)");
  EXPECT_EQ(scenarioError(d, R"("static_map": 3)"), "/static_map: must be a string, not a number");
  EXPECT_EQ(scenarioError(d, R"("static_map": "big.yaml")"),
            "/static_map: the map (41 x 41) is more than 4 times the world (10 x 10) on a side; "
            "crop it to the world");
  EXPECT_EQ(scenarioError(d, R"("static_map": "far.yaml")"),
            "/static_map: the map ([10, 0] to [12, 2]) does not overlap the world");
  // The start (0.5, 1.5) is in the occupied cell; (1.1, 1.5) is 0.1 from it, within the radius 0.2;
  // (1.25, 1.5) is 0.25 from it, clear.
  EXPECT_EQ(
      scenarioError(d, R"("static_map": "ok.yaml")", R"("start": [0.5, 1.5], "goal": [9, 9])"),
      "/robot/start: inside static geometry (the robot's disc of radius 0.2 overlaps it; its "
      "centre is 0 "
      "from it)");
  EXPECT_EQ(
      scenarioError(d, R"("static_map": "ok.yaml")", R"("start": [1.1, 1.5], "goal": [9, 9])"),
      "/robot/start: inside static geometry (the robot's disc of radius 0.2 overlaps it; its "
      "centre is 0.1 "
      "from it)");
  EXPECT_EQ(
      scenarioError(d, R"("static_map": "ok.yaml")", R"("start": [1.25, 1.5], "goal": [9, 9])"),
      "");
  EXPECT_EQ(scenarioError(d, R"("static_polygons": [[[8, 8], [10, 8], [10, 10]]])"),
            "/robot/goal: inside static geometry (the robot's disc of radius 0.2 overlaps it; its "
            "centre is 0 from "
            "it)");
  // Polygons: shapes, then simplicity.
  EXPECT_EQ(scenarioError(d, R"("static_polygons": {})"),
            "/static_polygons: must be an array of polygons [[x, y], ...], not an object");
  EXPECT_EQ(scenarioError(d, R"("static_polygons": [[[3, 3], [4, 4]]])"),
            "/static_polygons/0: must have at least 3 vertices (has 2)");
  EXPECT_EQ(scenarioError(d, R"("static_polygons": [[[3, 3], [4, 4], "x"]])"),
            "/static_polygons/0/2: must be an array of two numbers [x, y]");
  EXPECT_EQ(scenarioError(d, R"("static_polygons": [[[3, 3], [5, 5], [5, 3], [3, 5]]])"),
            "/static_polygons/0: is not simple: edges 0 and 2 cross or touch");
  EXPECT_EQ(scenarioError(d, R"("static_polygons": [[[3, 3], [5, 3], [4, 3]]])"),
            "/static_polygons/0: edges 0 and 1 fold back on each other");
  EXPECT_EQ(scenarioError(d, R"("static_polygons": [[[3, 3], [5, 3], [5, 3], [4, 5]]])"),
            "/static_polygons/0: vertices 1 and 2 are the same point");
  // A square with a spike that doubles back along its own edge: edges 3 and 4 fold.
  EXPECT_EQ(
      scenarioError(d, R"("static_polygons": [[[3, 3], [5, 3], [5, 5], [3, 5], [3, 6], [3, 4]]])"),
      "/static_polygons/0: edges 3 and 4 fold back on each other");
  // Two squares touching at a vertex (a figure eight through one point).
  EXPECT_EQ(
      scenarioError(
          d,
          R"("static_polygons": [[[3, 3], [4, 3], [4, 4], [5, 4], [5, 5], [4, 5], [4, 4], [3, 4]]])"),
      "/static_polygons/0: is not simple: edges 1 and 5 cross or touch");
  EXPECT_EQ(
      scenarioError(
          d, R"("static_polygons": [[[3, 3], [4, 3], [4, 4], [3, 4]], [[6, 6], [7, 6], [7, 7]]])"),
      "");
}

TEST(ScenarioStatics, PolygonLimits) {
  TempDir d;
  std::string many = R"("static_polygons": [[)";
  for (std::size_t i = 0; i <= ScenarioLimits::kMaxPolygonVertices; ++i)
    many += (i ? ", " : "") + std::string("[3, ") + std::to_string(3 + i * 1e-4) + "]";
  many += "]]";
  EXPECT_EQ(scenarioError(d, many), "/static_polygons/0: has more than 1000 vertices (the limit)");
}

}  // namespace
}  // namespace gaplan
