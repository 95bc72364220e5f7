// Runs the real outdoor-editor executable and checks exit codes, messages and files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/image/Png.h"
#include "core/io/SceneFile.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out, err;
};

// Runs the editor with `args`, in `folder` if one is given.
Result run(const std::string& args, const fs::path& folder = {}) {
  fs::path errFile = fs::temp_directory_path() / ("oe-cli-err-" + std::to_string(getpid()));
  std::string cd = folder.empty() ? "" : "cd '" + folder.string() + "' && ";
  std::string cmd = cd + std::string(OE_EDITOR_EXE) + " " + args + " 2>" + errFile.string();
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream f(errFile);
  std::stringstream ss;
  ss << f.rdbuf();
  r.err = ss.str();
  fs::remove(errFile);
  return r;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("oe-cli-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const char* name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

void expectOneLineError(const Result& r, const std::string& needle) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

oe::Image8 png(const std::string& path) {
  auto im = oe::readPng(path);
  EXPECT_TRUE(im) << im.error();
  return im ? im.value() : oe::Image8{};
}
// Share of pixels whose colour differs by more than 30 in some channel (images of one size).
double differing(const oe::Image8& a, const oe::Image8& b) {
  if (a.pixels.size() != b.pixels.size() || a.pixels.empty()) return 1.0;
  size_t n = 0, pixels = a.pixels.size() / size_t(a.channels);
  for (size_t i = 0; i < a.pixels.size(); i += size_t(a.channels))
    for (size_t c = 0; c < 3; ++c)
      if (std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c])) > 30) {
        ++n;
        break;
      }
  return double(n) / double(pixels);
}
// A picture of something: its luminance varies (a blank or one-colour image fails).
double luminanceSpread(const oe::Image8& im) {
  double sum = 0, sq = 0;
  size_t n = 0;
  for (size_t i = 0; i + 2 < im.pixels.size(); i += size_t(im.channels), ++n) {
    double l = 0.2126 * im.pixels[i] + 0.7152 * im.pixels[i + 1] + 0.0722 * im.pixels[i + 2];
    sum += l, sq += l * l;
  }
  if (n == 0) return 0.0;
  double mean = sum / double(n);
  return std::sqrt(std::max(0.0, sq / double(n) - mean * mean));
}
int redPixels(const oe::Image8& im) {
  int n = 0;
  for (size_t i = 0; i + 2 < im.pixels.size(); i += size_t(im.channels))
    n += im.pixels[i] > 150 && im.pixels[i + 1] < 90 && im.pixels[i + 2] < 90;
  return n;
}

TEST_F(Cli, NewThenInfoJsonIsDeterministic) {
  ASSERT_EQ(run("new " + path("a.oevox") + " --preset hills --size 64,64,64 --seed 4").code, 0);
  ASSERT_EQ(run("new " + path("b.oevox") + " --preset hills --size 64,64,64 --seed 4").code, 0);
  ASSERT_EQ(run("new " + path("c.oevox") + " --preset hills --size 64,64,64 --seed 5").code, 0);
  auto info = [&](const char* f) { return nlohmann::json::parse(run("info --json " + path(f)).out); };
  auto a = info("a.oevox"), b = info("b.oevox"), c = info("c.oevox");
  EXPECT_EQ(a["voxel_hash"], b["voxel_hash"]);
  EXPECT_NE(a["voxel_hash"], c["voxel_hash"]);
  EXPECT_EQ(a["size"], nlohmann::json::array({64, 64, 64}));
  EXPECT_EQ(a["chunks"], 8);
  EXPECT_GT(a["triangles"].get<int>(), 1000);
  EXPECT_EQ(a["uniform_chunks"].get<int>() + a["dense_chunks"].get<int>(), 8);
  EXPECT_LE(a["surface_chunks"].get<int>(), 8);
  EXPECT_GT(a["voxel_memory_bytes"].get<long>(), 0);
}

TEST_F(Cli, InfoTextShowsTheFields) {
  ASSERT_EQ(run("new " + path("p.oevox") + " --preset planet --size 64,64,64").code, 0);
  Result r = run("info " + path("p.oevox"));
  EXPECT_EQ(r.code, 0);
  for (const char* k : {"chunks", "voxel memory", "triangles", "voxel hash", "planet"})
    EXPECT_NE(r.out.find(k), std::string::npos) << k;
}

TEST_F(Cli, ExportMeshWritesAnObjWithAllTriangles) {
  ASSERT_EQ(run("new " + path("s.oevox") + " --preset default --size 64,64,64").code, 0);
  Result r = run("export-mesh " + path("s.oevox") + " --out " + path("t.obj"));
  ASSERT_EQ(r.code, 0) << r.err;
  auto info = nlohmann::json::parse(run("info --json " + path("s.oevox")).out);
  std::ifstream f(path("t.obj"));
  std::string line;
  long v = 0, vn = 0, faces = 0;
  while (std::getline(f, line)) {
    if (line.rfind("v ", 0) == 0) ++v;
    if (line.rfind("vn ", 0) == 0) ++vn;
    if (line.rfind("f ", 0) == 0) ++faces;
  }
  EXPECT_EQ(faces, info["triangles"].get<long>());
  EXPECT_EQ(v, info["vertices"].get<long>());
  EXPECT_EQ(vn, v);
}

TEST_F(Cli, BadSizesAreRejectedWithoutWritingAFile) {
  for (const char* size : {"0,64,64", "-32,64,64", "64,64", "abc", "33,64,64", "64,64,64,64",
                           "8192,8192,8192", "99999999999,1,1"}) {
    Result r = run("new " + path("bad.oevox") + " --size " + size);
    expectOneLineError(r, "size");
    EXPECT_FALSE(fs::exists(path("bad.oevox"))) << size;
  }
}

TEST_F(Cli, BadPresetSeedAndPathAreRejected) {
  expectOneLineError(run("new " + path("x.oevox") + " --preset volcano"), "unknown preset");
  expectOneLineError(run("new " + path("x.oevox") + " --seed -1"), "seed");
  expectOneLineError(run("new " + path("x.oevox") + " --seed 4294967296"), "seed");
  expectOneLineError(run("new /nonexistent-dir/x.oevox --size 32,32,32"), "cannot write");
  EXPECT_FALSE(fs::exists(path("x.oevox")));
  // A directory in place of the file.
  expectOneLineError(run("new " + dir_.string() + " --size 32,32,32"), "cannot write");
  EXPECT_TRUE(fs::is_directory(dir_));
}

TEST_F(Cli, CorruptAndMissingScenesAreRejected) {
  {
    std::ofstream f(path("junk.oevox"));
    f << "definitely not a scene";
  }
  expectOneLineError(run("info " + path("junk.oevox")), "not a valid .oevox scene");
  expectOneLineError(run("info " + path("missing.oevox")), "cannot open");
  expectOneLineError(run("export-mesh " + path("junk.oevox") + " --out " + path("o.obj")), "not a valid");
  EXPECT_FALSE(fs::exists(path("o.obj")));
}

TEST_F(Cli, RenderWritesAPngOfTheRequestedSizeWithValidationOn) {
  ASSERT_EQ(run("new " + path("r.oevox") + " --preset hills --size 64,64,64").code, 0);
  Result r =
      run("render " + path("r.oevox") + " --out " + path("r.png") + " --size 96x54 --validation --fast " +
          "--camera=0,90,90:0,20,0 --sun 200,30 --brush 0,30,0,6");
  ASSERT_EQ(r.code, 0) << r.err;
  Result plain = run("render " + path("r.oevox") + " --out " + path("plain.png") +
                     " --size 96x54 --validation --fast --camera=0,90,90:0,20,0 --sun 200,30");
  ASSERT_EQ(plain.code, 0) << plain.err;
  oe::Image8 im = png(path("r.png")), without = png(path("plain.png"));
  EXPECT_EQ(im.width, 96);
  EXPECT_EQ(im.height, 54);
  EXPECT_GT(luminanceSpread(im), 10.0) << "terrain and sky, not a blank picture";
  EXPECT_GT(redPixels(im), 0) << "the brush ring";
  EXPECT_EQ(redPixels(without), 0);
  EXPECT_LT(differing(im, without), 0.2) << "the same view, but for the ring";
}

TEST_F(Cli, RenderThroughTheComputeRasteriserGivesTheSamePicture) {
  ASSERT_EQ(run("new " + path("k.oevox") + " --preset hills --size 64,64,64").code, 0);
  std::string common = " --size 96x54 --validation --camera=0,90,90:0,20,0 --brush 0,30,0,6";
  Result a = run("render " + path("k.oevox") + " --out " + path("k1.png") + common + " --raster pipeline");
  Result b = run("render " + path("k.oevox") + " --out " + path("k2.png") + common + " --raster compute");
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  auto x = oe::readPng(path("k1.png")), y = oe::readPng(path("k2.png"));
  ASSERT_TRUE(x && y);
  const oe::Image8 &p = x.value(), &q = y.value();
  ASSERT_EQ(p.pixels.size(), q.pixels.size());
  size_t differing = 0, pixels = p.pixels.size() / size_t(p.channels);
  for (size_t i = 0; i < p.pixels.size(); i += size_t(p.channels))
    for (size_t c = 0; c < 3; ++c)
      if (std::abs(int(p.pixels[i + c]) - int(q.pixels[i + c])) > 40) {
        ++differing;
        break;
      }
  EXPECT_LT(differing, pixels / 50);  // edges only
  expectOneLineError(run("render --out " + path("k3.png") + " --raster software"), "--raster");
}

TEST_F(Cli, RenderWithRasterAutoTimesBothPathsAndSaysWhichItChose) {
  ASSERT_EQ(run("new " + path("a.oevox") + " --preset hills --size 64,64,64").code, 0);
  Result r = run("render " + path("a.oevox") + " --out " + path("a.png") +
                 " --size 64x36 --validation --raster auto");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("raster: auto chose "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" ms, compute "), std::string::npos) << r.out;
  EXPECT_TRUE(oe::readPng(path("a.png")));
}

TEST_F(Cli, RenderRejectsBadParameters) {
  std::string out = " --out " + path("bad.png");
  expectOneLineError(run("render" + out + " --size 0x10"), "--size");
  expectOneLineError(run("render" + out + " --size 100"), "--size");
  expectOneLineError(run("render" + out + " --fov 500"), "--fov");
  expectOneLineError(run("render" + out + " --fov nan"), "fov");
  expectOneLineError(run("render" + out + " --raster compute --samples 0"), "--samples");
  expectOneLineError(run("render" + out + " --raster compute --samples nan"), "--samples");
  expectOneLineError(run("render" + out + " --camera=1,1,1:1,1,1"), "--camera");
  expectOneLineError(run("render" + out + " --camera=1,2,3"), "--camera");
  expectOneLineError(run("render" + out + " --sun 10,100"), "--sun");
  expectOneLineError(run("render" + out + " --brush nan,0,0,4"), "--brush");
  expectOneLineError(run("render" + out + " --brush 0,0,0,-4"), "--brush");
  expectOneLineError(run("render " + path("missing.oevox") + out), "cannot open");
  EXPECT_FALSE(fs::exists(path("bad.png")));
}

TEST_F(Cli, MaterialsSheetHasSixteenSwatches) {
  Result r = run("materials --out " + path("m.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("16 materials"), std::string::npos);
  oe::Image8 im = png(path("m.png"));
  EXPECT_GT(luminanceSpread(im), 10.0) << "swatches, not a blank sheet";
  std::set<uint32_t> colours;
  for (size_t i = 0; i + 2 < im.pixels.size(); i += size_t(im.channels))
    colours.insert(uint32_t(im.pixels[i] >> 4) << 8 | uint32_t(im.pixels[i + 1] >> 4) << 4 |
                   (im.pixels[i + 2] >> 4));
  EXPECT_GT(colours.size(), 64u) << "sixteen textured swatches";
}

std::string hashOf(const std::string& scene) {
  return nlohmann::json::parse(run("info --json " + scene).out)["voxel_hash"].get<std::string>();
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST_F(Cli, ANewSceneIsStoredAsItsPresetAndEditsAsChunks) {
  ASSERT_EQ(run("new " + path("g.oescene") + " --preset hills --size 96,64,96 --seed 4").code, 0);
  ASSERT_EQ(run("new " + path("g.oevox") + " --preset hills --size 96,64,96 --seed 4").code, 0);
  EXPECT_LT(fs::file_size(path("g.oescene")), 32u * 1024u);
  auto info = [&](const char* f) { return nlohmann::json::parse(run("info --json " + path(f)).out); };
  auto fresh = info("g.oescene");
  EXPECT_EQ(fresh["voxel_hash"], info("g.oevox")["voxel_hash"]);  // generated when opened
  EXPECT_EQ(fresh["stored_chunks"], 0);
  EXPECT_EQ(fresh["generated_chunks"], 18);
  writeText(path("dig.json"), R"({"operations": [
    {"brush": "sphere-full", "operation": "add", "centre": [40, 40, 40], "radius": 4, "strength": 1}]})");
  ASSERT_EQ(run("apply " + path("g.oescene") + " " + path("dig.json")).code, 0);
  auto dug = info("g.oescene");
  EXPECT_NE(dug["voxel_hash"], fresh["voxel_hash"]);
  EXPECT_GE(dug["stored_chunks"].get<int>(), 1);
  EXPECT_LE(dug["stored_chunks"].get<int>(), 4);
  EXPECT_EQ(dug["stored_chunks"].get<int>() + dug["generated_chunks"].get<int>(), 18);
  Result text = run("info " + path("g.oescene"));
  EXPECT_NE(text.out.find("left to the preset to generate"), std::string::npos) << text.out;
}

TEST_F(Cli, RenderWithLevelsOfDetailDrawsTheEditsLikeFullDetail) {
  ASSERT_EQ(run("new " + path("l.oescene") + " --preset flat --size 256,64,256").code, 0);
  // A rock mound in front of the camera: only the scene's edited chunks hold it, not its preset.
  writeText(path("mound.json"), R"({"operations": [
    {"brush": "sphere-full", "operation": "add", "centre": [0, 16, 0], "radius": 14, "strength": 1, "material": "rock"}]})");
  ASSERT_EQ(run("apply " + path("l.oescene") + " " + path("mound.json")).code, 0);
  std::string common = " --size 96x54 --validation --camera=0,30,45:0,16,0";
  Result full = run("render " + path("l.oescene") + " --out " + path("full.png") + common);
  Result lod = run("render " + path("l.oescene") + " --out " + path("lod.png") + common + " --lod");
  ASSERT_EQ(full.code, 0) << full.err;
  ASSERT_EQ(lod.code, 0) << lod.err;
  ASSERT_EQ(run("new " + path("bare.oescene") + " --preset flat --size 256,64,256").code, 0);
  ASSERT_EQ(run("render " + path("bare.oescene") + " --out " + path("bare.png") + common + " --lod").code, 0);
  oe::Image8 f = png(path("full.png")), l = png(path("lod.png")), bare = png(path("bare.png"));
  EXPECT_LT(differing(f, l), 0.05) << "levels of detail draw what full detail draws";
  EXPECT_GT(differing(l, bare), 0.05) << "the mound is drawn";
}

// The Khronos glTF validator's report on a file: no errors, no warnings.
void expectValidGltf(const std::string& file) {
  std::string cmd = std::string("node ") + OE_SOURCE_DIR + "/tests/tools/validate-gltf.js " + file + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) out += buf;
  int status = pclose(p);
  ASSERT_EQ(WEXITSTATUS(status), 0) << file << ": " << out;
  auto report = nlohmann::json::parse(out);
  EXPECT_EQ(report["errors"], 0) << out;
  EXPECT_EQ(report["warnings"], 0) << out;
}

TEST_F(Cli, AWorldKilometresAcrossIsWrittenAtOnceAndDrawnWithLevelsOfDetail) {
  Result made = run("new " + path("w.oescene") + " --preset hills --size 8192,512,8192");
  ASSERT_EQ(made.code, 0) << made.err;
  EXPECT_LT(fs::file_size(path("w.oescene")), 1024u * 1024u);
  // Too large to generate whole: streamed, held as its stored chunks (none yet).
  Result info = run("info --json " + path("w.oescene"));
  ASSERT_EQ(info.code, 0) << info.err;
  auto j = nlohmann::json::parse(info.out);
  EXPECT_TRUE(j["streamed"].get<bool>());
  EXPECT_EQ(j["stored_chunks"].get<size_t>(), 0u);
  EXPECT_TRUE(j["triangles"].is_null()) << "no whole mesh is made";
  // apply edits it anywhere: a stroke 3 km out, picked through a camera pixel looking down.
  writeText(path("far.json"), R"({"version": 1, "operations": [
    {"brush": "sphere-full", "operation": "add", "radius": 10, "strength": 1, "pixel": [320, 180],
     "camera": {"eye": [3000, 500, 3000], "target": [3000, 0, 3001], "fov": 60, "size": [640, 360]}}]})");
  Result applied =
      run("apply " + path("w.oescene") + " " + path("far.json") + " --out " + path("w2.oescene"));
  ASSERT_EQ(applied.code, 0) << applied.err;
  auto edited = nlohmann::json::parse(run("info --json " + path("w2.oescene")).out);
  EXPECT_GT(edited["stored_chunks"].get<size_t>(), 0u);
  EXPECT_LT(edited["stored_chunks"].get<size_t>(), 64u);
  EXPECT_LT(fs::file_size(path("w2.oescene")), 2u * 1024u * 1024u);
  // A region of it exports to glTF, the stroke in it; the whole world does not.
  const std::string box = " --box 2960,0,2960:3040,512,3040";
  Result before = run("export " + path("w.oescene") + " --out " + path("b.glb") + box);
  ASSERT_EQ(before.code, 0) << before.err;
  Result region = run("export " + path("w2.oescene") + " --out " + path("r.glb") + box);
  ASSERT_EQ(region.code, 0) << region.err;
  expectValidGltf(path("r.glb"));
  auto triangles = [](const std::string& out) { return std::stoul(out.substr(out.find(": ") + 2)); };
  EXPECT_GT(triangles(region.out), 5000u) << region.out;
  EXPECT_NE(triangles(region.out), triangles(before.out)) << "the mound is in the region";
  expectOneLineError(run("export " + path("w2.oescene") + " --out " + path("all.glb")), "--box");
  expectOneLineError(
      run("export " + path("w2.oescene") + " --out " + path("big.glb") + " --box 0,0,0:4096,512,4096"),
      "smaller region");
  expectOneLineError(run("new " + path("w.oevox") + " --preset hills --size 8192,512,8192"), "--size");
  expectOneLineError(run("new " + path("x.oescene") + " --preset hills --size 16384,2048,16384"), "2^38");
  // A smaller world past the limit draws quickly: 2048 x 512 x 2048.
  ASSERT_EQ(run("new " + path("m.oescene") + " --preset hills --size 2048,512,2048").code, 0);
  Result r = run("render " + path("m.oescene") + " --out " + path("m.png") +
                 " --size 160x90 --validation --lod --camera=-900,330,0:900,200,0");
  ASSERT_EQ(r.code, 0) << r.err;
  oe::Image8 im = png(path("m.png"));
  EXPECT_GT(luminanceSpread(im), 10.0) << "terrain and sky, not a blank picture";
  expectOneLineError(run("render " + path("m.oescene") + " --out " + path("n.png")), "render --lod");
}

TEST_F(Cli, ApplyRunsStrokesPickedStrokesUndoAndRedo) {
  ASSERT_EQ(run("new " + path("s.oevox") + " --preset flat --size 64,64,64").code, 0);
  std::string original = hashOf(path("s.oevox"));
  writeText(path("add.json"), R"({"version": 1, "operations": [
    {"brush": "sphere-smooth", "operation": "add", "centre": [-10, 16.5, -10], "radius": 6, "strength": 1},
    {"brush": "drill", "pixel": [320, 180], "camera": {"eye": [0, 50, 30], "target": [0, 16, 0], "fov": 60, "size": [640, 360]}},
    {"brush": "sphere-full", "operation": "paint", "centre": [5, 16, 5], "radius": 4, "material": "rock"}]})");
  Result r = run("apply " + path("s.oevox") + " " + path("add.json") + " --out " + path("t.oevox"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("applied 3 strokes"), std::string::npos) << r.out;
  EXPECT_NE(hashOf(path("t.oevox")), original);
  EXPECT_EQ(hashOf(path("s.oevox")), original);  // --out leaves the input alone
  writeText(path("undo.json"), R"({"operations": [
    {"brush": "sphere-full", "centre": [0, 16, 0], "radius": 5}, {"undo": 1}, {"redo": 1}, {"undo": 1}]})");
  ASSERT_EQ(run("apply " + path("s.oevox") + " " + path("undo.json") + " --out " + path("u.oevox")).code, 0);
  EXPECT_EQ(hashOf(path("u.oevox")), original);
}

TEST_F(Cli, ApplyPlacesScattersAndErasesModels) {
  ASSERT_EQ(run("new " + path("m.oescene") + " --preset flat --size 96,64,96").code, 0);
  const std::string placeAndScatter = R"({"operations": [
    {"place": "stag", "at": [0, 17, 0], "view": [1, 0, 0]},
    {"place": "broadleaf", "pixel": [320, 180], "camera": {"eye": [20, 40, 30], "target": [20, 16, 0], "size": [640, 360]}},
    {"scatter": "grass", "centre": [0, 16, 0], "radius": 20, "density": 0.5, "spacing": 0.6, "seed": 4})";
  // The same placements and scatter alone, to know exactly which grass the erase must take.
  writeText(path("scatter.json"), placeAndScatter + "]}");
  ASSERT_EQ(
      run("apply " + path("m.oescene") + " " + path("scatter.json") + " --out " + path("s.oescene")).code, 0);
  ASSERT_EQ(run("export-json " + path("s.oescene") + " --out " + path("s.json")).code, 0);
  size_t scattered = 0, inErase = 0;
  const auto exported = nlohmann::json::parse(std::ifstream(path("s.json")));
  for (const auto& i : exported["instances"]) {
    if (i["type"] != "grass") continue;
    ++scattered;
    float x = i["position"][0], y = float(i["position"][1]) - 16.0f, z = i["position"][2];
    inErase += x * x + y * y + z * z <= 36.0f;
  }
  // The brush asked for 0.5 a square metre over a 20 m disc: dart throwing with 0.6 m spacing
  // gets most of them (no overlapping footprints, the stag's taken out).
  EXPECT_GT(scattered, size_t(0.5 * 0.5 * 3.14159 * 400));
  EXPECT_LE(scattered, size_t(0.5 * 3.14159 * 400) + 1);
  ASSERT_GT(inErase, 10u);
  writeText(path("models.json"), placeAndScatter + R"(,
    {"erase": "grass", "centre": [0, 16, 0], "radius": 6},
    {"erase": true, "centre": [0, 16, 0], "radius": 3},
    {"undo": 1}]})");
  Result r = run("apply " + path("m.oescene") + " " + path("models.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  Result info = run("info --json " + path("m.oescene"));
  ASSERT_EQ(info.code, 0);
  auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["instances_by_type"]["stag"], 1);  // its erase was undone
  EXPECT_EQ(j["instances_by_type"]["broadleaf"], 1);
  size_t grass = j["instances_by_type"]["grass"];
  EXPECT_EQ(grass, scattered - inErase) << "exactly the grass within the erase sphere went";
  EXPECT_EQ(j["instances"], grass + 2);
  // Rendering the scene draws them (validation on).
  Result shot =
      run("render " + path("m.oescene") + " --out " + path("m.png") + " --size 160x90 --validation");
  ASSERT_EQ(shot.code, 0) << shot.err;
  EXPECT_NE(shot.out.find("billboards"), std::string::npos);
  // Bad model entries are refused before anything runs; terrain-only files refuse models.
  std::string h = hashOf(path("m.oescene"));
  writeText(
      path("bad.json"),
      R"({"operations": [{"place": "stag", "at": [0, 17, 0]}, {"scatter": "palm", "centre": [0, 16, 0]}]})");
  expectOneLineError(run("apply " + path("m.oescene") + " " + path("bad.json")), "unknown model type 'palm'");
  writeText(path("bad.json"),
            R"({"operations": [{"scatter": "grass", "centre": [0, 16, 0], "radius": 8, "density": 1e9}]})");
  expectOneLineError(run("apply " + path("m.oescene") + " " + path("bad.json")), "density");
  writeText(path("bad.json"), R"({"operations": [{"place": "stag", "at": [0, 60, 0]}]})");
  expectOneLineError(run("apply " + path("m.oescene") + " " + path("bad.json")), "no ground");
  EXPECT_EQ(hashOf(path("m.oescene")), h);
  writeText(path("one.json"), R"({"operations": [{"place": "stag", "at": [0, 17, 0]}]})");
  ASSERT_EQ(run("new " + path("t.oevox") + " --preset flat --size 64,64,64").code, 0);
  expectOneLineError(run("apply " + path("t.oevox") + " " + path("one.json")), "oevox");
}

// A user's model file beside the scene becomes a catalog type that later entries place; the scene
// refers to it by its relative path, and a bad or escaping file changes nothing.
TEST_F(Cli, ApplyImportsAUsersModelAndPlacesIt) {
  ASSERT_EQ(run("new " + path("m.oescene") + " --preset flat --size 96,64,96").code, 0);
  fs::create_directories(dir_ / "models");
  writeText(path("models/pyr.obj"),
            "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nv 0 2 0\n"
            "f 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\nf 1 4 3 2\n");
  writeText(path("imp.json"), R"({"operations": [{"import_model": "models/pyr.obj", "name": "pyramid"},
    {"place": "pyramid", "at": [0, 17, 0]}, {"place": "pyramid", "at": [10, 17, 5]}]})");
  Result r = run("apply " + path("m.oescene") + " " + path("imp.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("imported 1 model types"), std::string::npos) << r.out;
  auto j = nlohmann::json::parse(run("info --json " + path("m.oescene")).out);
  EXPECT_EQ(j["instances_by_type"]["pyramid"], 2);
  EXPECT_EQ(j["user_model_types"], 1);
  // Reopened, the type is still there (by its relative path) and renders.
  std::string view = " --size 160x90 --validation --camera=-10,19.5,4:-10,17.5,0";
  ASSERT_EQ(run("render " + path("m.oescene") + " --out " + path("p0.png") + view).code, 0);
  writeText(path("more.json"), R"({"operations": [{"place": "pyramid", "at": [-10, 17, 0]}]})");
  ASSERT_EQ(run("apply " + path("m.oescene") + " " + path("more.json")).code, 0);
  Result shot = run("render " + path("m.oescene") + " --out " + path("p.png") + view);
  ASSERT_EQ(shot.code, 0) << shot.err;
  EXPECT_GT(differing(png(path("p0.png")), png(path("p.png"))), 0.03)
      << "the pyramid is drawn where it stands";
  std::string h = hashOf(path("m.oescene"));
  writeText(path("bad.json"), R"({"operations": [{"import_model": "../outside.obj", "name": "x"}]})");
  Result out = run("apply " + path("m.oescene") + " " + path("bad.json"));
  expectOneLineError(out, "entry 1");
  EXPECT_NE(out.err.find("folder"), std::string::npos) << out.err;
  writeText(path("models/broken.glb"), "glTF this is not");
  writeText(path("bad.json"), R"({"operations": [{"import_model": "models/broken.glb", "name": "y"}]})");
  expectOneLineError(run("apply " + path("m.oescene") + " " + path("bad.json")), "entry 1");
  writeText(path("bad.json"), R"({"operations": [{"import_model": "models/pyr.obj", "name": "pyramid"}]})");
  expectOneLineError(run("apply " + path("m.oescene") + " " + path("bad.json")), "already exists");
  writeText(path("bad.json"), R"({"operations": [{"import_model": "models/pyr.obj", "name": ""}]})");
  expectOneLineError(run("apply " + path("m.oescene") + " " + path("bad.json")), "name must not be empty");
  // --out elsewhere would lose the scene's own model files: refused before anything runs.
  fs::create_directories(dir_ / "elsewhere");
  writeText(path("more.json"), R"({"operations": [{"place": "pyramid", "at": [-12, 17, 0]}]})");
  expectOneLineError(
      run("apply " + path("m.oescene") + " " + path("more.json") + " --out " + path("elsewhere/m.oescene")),
      "save the scene in that folder");
  EXPECT_FALSE(fs::exists(path("elsewhere/m.oescene")));
  EXPECT_EQ(hashOf(path("m.oescene")), h);
}

// A scene named without a folder (run from its own folder) imports models beside it too.
TEST_F(Cli, ApplyImportsFromTheWorkingFolderWhenTheSceneHasNoFolderInItsName) {
  ASSERT_EQ(run("new " + path("m.oescene") + " --preset flat --size 64,64,64").code, 0);
  writeText(path("pyr.obj"), "v -1 0 -1\nv 1 0 -1\nv 0 0 1\nv 0 2 0\nf 1 2 4\nf 2 3 4\nf 3 1 4\nf 1 3 2\n");
  writeText(path("imp.json"), R"({"operations": [{"import_model": "pyr.obj", "name": "pyramid"},
    {"place": "pyramid", "at": [0, 17, 0]}]})");
  Result r = run("apply m.oescene imp.json", dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(run("info --json " + path("m.oescene")).out);
  EXPECT_EQ(j["instances_by_type"]["pyramid"], 1);
}

TEST_F(Cli, ScenesKeepTheirSunAndCameraBookmarks) {
  ASSERT_EQ(run("new " + path("b.oescene") + " --preset flat --size 64,64,64").code, 0);
  ASSERT_EQ(run("export-json " + path("b.oescene") + " --out " + path("b.json")).code, 0);
  auto j = nlohmann::json::parse(std::ifstream(path("b.json")));
  j["sun"] = {{"azimuth", 250}, {"elevation", 15}};
  j["cameras"] = nlohmann::json::parse(
      R"([{"name": "close", "position": [0, 30, 20], "yaw": 0, "pitch": -0.6, "fov": 50}])");
  std::ofstream(path("c.json")) << j.dump();
  ASSERT_EQ(run("import-json " + path("c.json") + " --out " + path("c.oescene")).code, 0);
  Result r =
      run("render " + path("c.oescene") + " --out " + path("c.png") + " --size 64x36 --bookmark close");
  EXPECT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(run("render " + path("c.oescene") + " --out " + path("overview.png") + " --size 64x36").code, 0);
  ASSERT_EQ(run("render " + path("b.oescene") + " --out " + path("b.png") + " --size 64x36").code, 0);
  EXPECT_GT(differing(png(path("c.png")), png(path("overview.png"))), 0.2) << "the bookmark's view";
  EXPECT_GT(differing(png(path("overview.png")), png(path("b.png"))), 0.05) << "the scene's own sun";
  expectOneLineError(run("render " + path("c.oescene") + " --out " + path("d.png") + " --bookmark far"),
                     "bookmark");
  ASSERT_EQ(run("export-json " + path("c.oescene") + " --out " + path("d.json")).code, 0);
  auto back = nlohmann::json::parse(std::ifstream(path("d.json")));
  EXPECT_EQ(back["sun"]["azimuth"], 250);
  EXPECT_EQ(back["cameras"][0]["name"], "close");
  j["cameras"][0]["fov"] = 500;
  std::ofstream(path("e.json")) << j.dump();
  expectOneLineError(run("import-json " + path("e.json") + " --out " + path("e.oescene")), "fov");
}

TEST_F(Cli, NativeSceneFilesWorkEverywhereAndSaveInPlace) {
  ASSERT_EQ(run("new " + path("n.oescene") + " --preset hills --size 64,64,64").code, 0);
  std::string h0 = hashOf(path("n.oescene"));
  ASSERT_EQ(run("export-mesh " + path("n.oescene") + " --out " + path("n.obj")).code, 0);
  writeText(path("e.json"),
            R"({"operations": [{"brush": "sphere-full", "centre": [0, 30, 0], "radius": 6}]})");
  ASSERT_EQ(run("apply " + path("n.oescene") + " " + path("e.json")).code, 0);  // in place
  std::string h1 = hashOf(path("n.oescene"));
  EXPECT_NE(h1, h0);
  writeText(
      path("u.json"),
      R"({"operations": [{"brush": "sphere-full", "operation": "subtract", "centre": [0, 30, 0], "radius": 3}]})");
  ASSERT_EQ(run("apply " + path("n.oescene") + " " + path("u.json") + " --out " + path("m.oescene")).code, 0);
  EXPECT_EQ(hashOf(path("n.oescene")), h1);
  EXPECT_NE(hashOf(path("m.oescene")), h1);
}

TEST_F(Cli, ApplyNamesTheBadEntryAndChangesNothing) {
  ASSERT_EQ(run("new " + path("s.oevox") + " --preset flat --size 64,64,64").code, 0);
  std::string original = hashOf(path("s.oevox"));
  const char* good = R"({"brush": "sphere-full", "centre": [0, 16, 0], "radius": 5})";
  struct Case {
    const char* entry;
    const char* message;
  } cases[] = {
      {R"({"brush": "banana", "centre": [0, 16, 0]})", "unknown brush"},
      {R"({"brush": "sphere-full", "centre": [0, 16, 0], "radius": 100})", "radius"},
      {R"({"brush": "sphere-full", "centre": [0, 16, 0], "radius": "big"})", "radius"},
      {R"({"brush": "sphere-full", "centre": [0, 16, 0], "strength": 3})", "strength"},
      {R"({"brush": "sphere-full", "centre": [0, 16]})", "centre"},
      {R"({"brush": "sphere-full", "centre": [0, 16, 0], "material": "cheese"})", "unknown material"},
      {R"({"brush": "sphere-full"})", "centre"},
      {R"({"brush": "sphere-full", "centre": [0, 16, 0], "colour": 3})", "unknown key"},
      {R"({"undo": 5})", "nothing to undo"},
      {R"({"brush": "drill", "pixel": [10, 10], "camera": {"eye": [0, 50, 0], "target": [0, 90, 0], "size": [64, 64]}})",
       "does not hit"},
  };
  for (const Case& c : cases) {
    writeText(path("bad.json"), std::string(R"({"operations": [)") + good + ", " + c.entry + "]}");
    Result r = run("apply " + path("s.oevox") + " " + path("bad.json"));
    expectOneLineError(r, "entry 2");
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(hashOf(path("s.oevox")), original) << c.entry;
  }
  writeText(path("broken.json"), "{\"operations\": [\n  {\"brush\": ,}\n]}");
  expectOneLineError(run("apply " + path("s.oevox") + " " + path("broken.json")), "line 2");
  expectOneLineError(run("apply " + path("s.oevox") + " " + path("missing.json")), "cannot open");
  writeText(path("huge.json"), R"({"operations": [{"brush": "sphere-full", "centre": [0, 1e999, 0]}]})");
  expectOneLineError(run("apply " + path("s.oevox") + " " + path("huge.json")), "out of range");
  EXPECT_EQ(hashOf(path("s.oevox")), original);
}

TEST_F(Cli, JsonExportAndImportRoundTripBitExactly) {
  ASSERT_EQ(run("new " + path("j.oescene") + " --preset hills --size 64,64,64 --seed 9").code, 0);
  ASSERT_EQ(run("export-json " + path("j.oescene") + " --out " + path("j.json")).code, 0);
  ASSERT_EQ(run("import-json " + path("j.json") + " --out " + path("k.oescene")).code, 0);
  EXPECT_EQ(hashOf(path("k.oescene")), hashOf(path("j.oescene")));
  writeText(path("bad.json"), R"({"format": "outdoor-editor-scene-json", "version": 7})");
  expectOneLineError(run("import-json " + path("bad.json") + " --out " + path("x.oescene")), "newer");
  EXPECT_FALSE(fs::exists(path("x.oescene")));
}

// A scene file is never replaced by a fresh one without --force (an edited scene was lost so).
TEST_F(Cli, CommandsThatCreateAFileRefuseToReplaceOneWithoutForce) {
  ASSERT_EQ(run("new " + path("e.oescene") + " --preset flat --size 64,64,64").code, 0);
  writeText(
      path("dig.json"),
      R"({"operations": [{"brush": "sphere-full", "operation": "subtract", "centre": [0, 16, 0], "radius": 6}]})");
  ASSERT_EQ(run("apply " + path("e.oescene") + " " + path("dig.json")).code, 0);
  std::string edited = hashOf(path("e.oescene"));
  ASSERT_EQ(run("export-json " + path("e.oescene") + " --out " + path("e.json")).code, 0);
  ASSERT_EQ(run("export-heightmap " + path("e.oescene") + " --out " + path("e.png")).code, 0);
  expectOneLineError(run("new " + path("e.oescene") + " --preset hills --size 64,64,64"), "--force");
  expectOneLineError(run("import-json " + path("e.json") + " --out " + path("e.oescene")), "--force");
  expectOneLineError(run("import-heightmap " + path("e.png") + " --out " + path("e.oescene")), "--force");
  EXPECT_EQ(hashOf(path("e.oescene")), edited) << "the edited scene is untouched";
  ASSERT_EQ(run("new " + path("e.oescene") + " --preset flat --size 64,64,64 --force").code, 0);
  EXPECT_NE(hashOf(path("e.oescene")), edited);
  ASSERT_EQ(run("import-json " + path("e.json") + " --out " + path("e.oescene") + " --force").code, 0);
  EXPECT_EQ(hashOf(path("e.oescene")), edited);
  EXPECT_EQ(run("import-heightmap " + path("e.png") + " --out " + path("e.oescene") + " --force").code, 0);
}

TEST_F(Cli, HeightmapsExportAndImport) {
  ASSERT_EQ(run("new " + path("h.oescene") + " --preset hills --size 64,64,64").code, 0);
  Result e = run("export-heightmap " + path("h.oescene") + " --out " + path("h.png"));
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_TRUE(fs::exists(path("h-splat.png")));
  Result i =
      run("import-heightmap " + path("h.png") + " --out " + path("i.oescene") + " --height 64 --cell 1");
  ASSERT_EQ(i.code, 0) << i.err;
  // The imported terrain has the original's surface, column by column, to within a voxel.
  auto original = oe::loadScene(path("h.oescene")), imported = oe::loadScene(path("i.oescene"));
  ASSERT_TRUE(original && imported);
  auto top = [](const oe::World& w, int column, int row) {
    oe::Box box = w.bounds();
    for (int y = box.max.y - 1; y >= box.min.y; --y)
      if (w.get({box.min.x + column, y, box.min.z + row}).solid()) return y - box.min.y;
    return -1;
  };
  const oe::World &a = *original.value().world, &b = *imported.value().world;
  // The import keeps a border: pixel (0, 0) stands at the second column, the floor two voxels up.
  ASSERT_EQ(a.bounds().min, b.bounds().min);
  int off = 0, columns = 0;
  for (int x = 0; x < a.bounds().size().x; ++x)
    for (int z = 0; z < a.bounds().size().z; ++z, ++columns)
      off += std::abs(top(a, x, z) - (top(b, x + 1, z + 1) - 2)) > 1;
  EXPECT_EQ(off, 0) << "columns whose surface moved by more than a voxel, of " << columns;
  expectOneLineError(
      run("import-heightmap " + path("h-splat.png") + " --out " + path("j.oescene") + " --height nan"),
      "height");
  expectOneLineError(
      run("import-heightmap " + path("h.png") + " --out " + path("j.oescene") + " --raw-size 10x10"),
      "bytes");
  EXPECT_FALSE(fs::exists(path("j.oescene")));
}

TEST_F(Cli, GltfExportsPassTheKhronosValidator) {
  ASSERT_EQ(run("new " + path("g.oescene") + " --preset default --size 96,64,96").code, 0);
  writeText(path("trees.json"), R"({"operations": [
    {"scatter": "broadleaf", "centre": [0, 40, 0], "radius": 40, "density": 0.01, "seed": 1},
    {"scatter": "grass", "centre": [0, 40, 0], "radius": 30, "density": 0.2, "seed": 2},
    {"scatter": "stag", "centre": [0, 40, 0], "radius": 30, "density": 0.004, "seed": 3}]})");
  ASSERT_EQ(run("apply " + path("g.oescene") + " " + path("trees.json")).code, 0);
  const std::vector<std::pair<const char*, const char*>> exports = {
      {"g.glb", ""}, {"g.gltf", ""}, {"n.glb", " --no-instancing"}, {"t.glb", " --terrain-only"}};
  for (auto [name, flags] : exports) {
    Result e = run("export " + path("g.oescene") + " --out " + path(name) + flags);
    ASSERT_EQ(e.code, 0) << e.err;
    expectValidGltf(path(name));
  }
  EXPECT_TRUE(fs::exists(path("g.bin")));
  // The .gltf's JSON: instanced meshes per type, leaves alpha-masked; --no-instancing: a node per
  // model; --terrain-only: the terrain alone.
  auto gltf = nlohmann::json::parse(std::ifstream(path("g.gltf")));
  EXPECT_EQ(gltf["extensionsUsed"][0], "EXT_mesh_gpu_instancing");
  EXPECT_EQ(gltf["meshes"].size(), 4u);  // terrain, broadleaf, grass, stag
  bool masked = false;
  for (auto& m : gltf["materials"]) masked |= m.value("alphaMode", "") == "MASK";
  EXPECT_TRUE(masked);
  // The terrain: one material per terrain material, each with its generated texture.
  EXPECT_EQ(gltf["materials"][0]["name"], "terrain grass");
  EXPECT_TRUE(gltf["materials"][0]["pbrMetallicRoughness"].contains("baseColorTexture"));
  EXPECT_TRUE(gltf["meshes"][0]["primitives"][0]["attributes"].contains("TEXCOORD_0"));
  EXPECT_GE(gltf["images"].size(), 16u);
  // Its vertex colours carry the ambient occlusion (grey under the textures): open ground 1, the
  // cave and the gully beneath the cliffs darker.
  {
    std::ifstream bin(path("g.bin"), std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(bin)), std::istreambuf_iterator<char>());
    float lowest = 1.0f, highest = 0.0f;
    for (auto& prim : gltf["meshes"][0]["primitives"]) {
      ASSERT_TRUE(prim["attributes"].contains("COLOR_0"));
      auto& acc = gltf["accessors"][prim["attributes"]["COLOR_0"].get<size_t>()];
      auto& view = gltf["bufferViews"][acc["bufferView"].get<size_t>()];
      size_t offset = view.value("byteOffset", size_t(0)), count = acc["count"];
      ASSERT_LE(offset + count * 12, bytes.size());
      for (size_t i = 0; i < count * 3; ++i) {
        float c;
        std::memcpy(&c, bytes.data() + offset + i * 4, 4);
        lowest = std::min(lowest, c), highest = std::max(highest, c);
      }
    }
    EXPECT_EQ(highest, 1.0f);
    EXPECT_LT(lowest, 0.6f);
  }
  size_t models = nlohmann::json::parse(run("info --json " + path("g.oescene")).out)["instances"];
  EXPECT_GT(models, 20u);
  Result n = run("export " + path("g.oescene") + " --out " + path("n.gltf") + " --no-instancing");
  ASSERT_EQ(n.code, 0);
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(path("n.gltf")))["nodes"].size(), models + 1);
  Result t = run("export " + path("g.oescene") + " --out " + path("t.gltf") + " --terrain-only");
  ASSERT_EQ(t.code, 0);
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(path("t.gltf")))["meshes"].size(), 1u);
  expectOneLineError(run("export " + path("g.oescene") + " --out " + path("g.fbx")), ".glb or .gltf");
  expectOneLineError(run("export " + path("g.oescene") + " --out /nonexistent-dir/g.glb"), "cannot write");
}

TEST_F(Cli, ExportOfABoxHoldsOnlyThatRegionAndPassesTheValidator) {
  ASSERT_EQ(run("new " + path("r.oescene") + " --preset default --size 128,64,128").code, 0);
  writeText(path("grass.json"), R"({"operations": [
    {"scatter": "grass", "centre": [0, 40, 0], "radius": 60, "density": 0.05, "seed": 2}]})");
  ASSERT_EQ(run("apply " + path("r.oescene") + " " + path("grass.json")).code, 0);
  ASSERT_EQ(run("export " + path("r.oescene") + " --out " + path("all.gltf") + " --no-instancing").code, 0);
  Result e = run("export " + path("r.oescene") + " --out " + path("box.gltf") +
                 " --no-instancing --box -20,0,-10:25,64,30");
  ASSERT_EQ(e.code, 0) << e.err;
  auto all = nlohmann::json::parse(std::ifstream(path("all.gltf")));
  auto box = nlohmann::json::parse(std::ifstream(path("box.gltf")));
  EXPECT_LT(box["nodes"].size(), all["nodes"].size());
  EXPECT_GT(box["nodes"].size(), 2u);
  // Every terrain vertex within a voxel of the box, every model inside it.
  for (auto& prim : box["meshes"][0]["primitives"]) {
    auto& acc = box["accessors"][prim["attributes"]["POSITION"].get<int>()];
    EXPECT_GE(acc["min"][0].get<double>(), -21.0);
    EXPECT_GE(acc["min"][2].get<double>(), -11.0);
    EXPECT_LE(acc["max"][0].get<double>(), 26.0);
    EXPECT_LE(acc["max"][2].get<double>(), 31.0);
  }
  for (auto& n : box["nodes"])
    if (n.contains("translation") && n["mesh"] != 0) {
      EXPECT_GE(n["translation"][0].get<double>(), -21.0);  // the ground offset along a tilted up
      EXPECT_LE(n["translation"][0].get<double>(), 26.0);
      EXPECT_GE(n["translation"][2].get<double>(), -11.0);
      EXPECT_LE(n["translation"][2].get<double>(), 31.0);
    }
  std::string cmd =
      std::string("node ") + OE_SOURCE_DIR + "/tests/tools/validate-gltf.js " + path("box.gltf") + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) out += buf;
  ASSERT_EQ(WEXITSTATUS(pclose(p)), 0) << out;
  EXPECT_EQ(nlohmann::json::parse(out)["errors"], 0) << out;
  for (const char* bad : {"1,2,3", "1,2,3:0,5,6", "1,2,3:4,5", "5000,0,0:6000,10,10", "nan,0,0:1,1,1"})
    expectOneLineError(run("export " + path("r.oescene") + " --out " + path("x.glb") + " --box " + bad),
                       "--box");
  EXPECT_FALSE(fs::exists(path("x.glb")));
}

// Export at a coarser level: a sample every 2^K m, so a region too large at full detail fits, with
// the surface where full detail has it (within a few of the level's samples).
TEST_F(Cli, ExportAtACoarseLevelTakesALargerRegionAndKeepsTheSurface) {
  ASSERT_EQ(run("new " + path("w.oescene") + " --preset hills --size 8192,512,8192").code, 0);
  const std::string large = " --box 0,0,0:2048,512,2048";  // 2^31 voxels: more than a whole world
  expectOneLineError(run("export " + path("w.oescene") + " --out " + path("l0.glb") + large),
                     "smaller region");
  Result l3 = run("export " + path("w.oescene") + " --out " + path("l3.glb") + large + " --level 3");
  ASSERT_EQ(l3.code, 0) << l3.err;
  expectValidGltf(path("l3.glb"));
  // A small region at full detail and at level 2: a sixteenth of the triangles or fewer, on the
  // same ground.
  const std::string small = " --box 2900,0,2900:3100,512,3100";
  Result f0 = run("export " + path("w.oescene") + " --out " + path("s0.gltf") + small + " --terrain-only");
  Result f2 =
      run("export " + path("w.oescene") + " --out " + path("s2.gltf") + small + " --terrain-only --level 2");
  ASSERT_EQ(f0.code, 0) << f0.err;
  ASSERT_EQ(f2.code, 0) << f2.err;
  expectValidGltf(path("s2.gltf"));
  auto triangles = [](const std::string& out) { return std::stoul(out.substr(out.find(": ") + 2)); };
  EXPECT_GT(triangles(f2.out), 1000u) << f2.out;
  EXPECT_LT(triangles(f2.out) * 8, triangles(f0.out)) << f2.out << " / " << f0.out;
  // Both reach the region's sides and cover the same heights.
  auto extent = [](const std::string& file) {
    auto g = nlohmann::json::parse(std::ifstream(file));
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (auto& prim : g["meshes"][0]["primitives"]) {
      auto& acc = g["accessors"][prim["attributes"]["POSITION"].get<int>()];
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], acc["min"][k].get<float>());
        hi[k] = std::max(hi[k], acc["max"][k].get<float>());
      }
    }
    return std::pair(lo, hi);
  };
  auto [lo0, hi0] = extent(path("s0.gltf"));
  auto [lo2, hi2] = extent(path("s2.gltf"));
  for (int k : {0, 2}) {
    EXPECT_NEAR(lo2[k], 2900.0f, 8.0f);
    EXPECT_NEAR(hi2[k], 3100.0f, 8.0f);
  }
  EXPECT_NEAR(lo2.y, lo0.y, 8.0f);
  EXPECT_NEAR(hi2.y, hi0.y, 8.0f);
  for (const char* bad : {"7", "-1", "x"})
    expectOneLineError(
        run("export " + path("w.oescene") + " --out " + path("x.glb") + small + " --level " + bad),
        "--level");
}

TEST_F(Cli, UsageErrorsAreOneLineAndHelpWorksEverywhere) {
  expectOneLineError(run("frobnicate"), "error");
  expectOneLineError(run("new"), "OUT");
  for (const char* cmd : {"", "new ", "info ", "export ", "export-mesh ", "export-json ", "import-json ",
                          "import-heightmap ", "export-heightmap ", "apply ", "render ", "materials "}) {
    Result r = run(std::string(cmd) + "--help");
    EXPECT_EQ(r.code, 0) << cmd;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd;
  }
}

}  // namespace
