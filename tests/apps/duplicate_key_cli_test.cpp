// A key written twice in any YAML file granary reads is one line naming the file, the line and
// the field, exit code 2, and nothing written: yaml-cpp alone would keep one of the two values.
#include <gtest/gtest.h>

#include <string>

#include "cli_fixture.hpp"

namespace granary::testing {
namespace {

struct DuplicateCase {
  const char* file;        // the file with the duplicate
  const char* text;        // its contents
  const char* command;     // granary's arguments; DIR is the scratch directory
  const char* line_field;  // ":LINE: FIELD" expected after the file name
};

const char* const kExperiment =
    "sensors:\n  - {name: a, model: vlp16, xyz_m: [0, 0, 1.9]}\n  - {name: b, model: vlp16, xyz_m: [0.5, 0, 1]}\n"
    "pipeline: {reference: a}\n";

const DuplicateCase kCases[] = {
    {"exp.yaml", "seed: 3\nsensors: []\nseed: 4\n", "simulate DIR/exp.yaml --out DIR/out", ":3: seed"},
    {"exp.yaml", "pipeline:\n  voxel_leaf_m: 0.1\n  voxel_leaf_m: 0.2\n", "run DIR/exp.yaml --out DIR/out",
     ":3: pipeline.voxel_leaf_m"},
    {"spec.yaml", "name: s\nexperiment: default\nseeds: 1\nseeds: 2\ngrid: {pipeline.voxel_leaf_m: [0.1]}\n",
     "sweep DIR/spec.yaml --out DIR/out", ":4: seeds"},
    {"scene.yaml", "preset: warehouse-empty\npreset: warehouse-equipment\n", "scene info DIR/scene.yaml", ":2: preset"},
    {"model.yaml", "pattern: spinning\ncolumns: 900\nelevations_deg: [0, 5]\ncolumns: 1800\n",
     "simulate DIR/exp.yaml --out DIR/out", ":4: columns"},
    {"init.yaml", "base_frame: base\nbase_frame: body\nsensors: {}\n",
     "register --cloud a=DIR/a.pcd --cloud b=DIR/b.pcd --init DIR/init.yaml --out DIR/out", ":2: base_frame"},
    {"pipe.yaml", "methods: [icp]\nmethods: [gicp]\n",
     "register --cloud a=DIR/a.pcd --cloud b=DIR/b.pcd --config DIR/pipe.yaml --out DIR/out", ":2: methods"},
};

std::string with_dir(std::string s, const std::string& dir) {
  for (std::size_t at = s.find("DIR"); at != std::string::npos; at = s.find("DIR", at + dir.size())) {
    s.replace(at, 3, dir);
  }
  return s;
}

TEST_F(CliTest, AKeyWrittenTwiceInAnyYamlFileIsOneLineExitTwoAndNothingWritten) {
  const std::string cloud =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
      "WIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n1 2 3\n";
  for (const DuplicateCase& c : kCases) {
    SCOPED_TRACE(c.command);
    fs::remove_all(dir / "out");
    write("a.pcd", cloud);
    write("b.pcd", cloud);
    write("exp.yaml", with_dir(std::string(kExperiment), dir.string()));
    if (std::string(c.file) == "model.yaml") {
      write("exp.yaml",
            "sensors:\n  - {name: a, model: model.yaml}\n  - {name: b, model: vlp16}\n"
            "pipeline: {reference: b}\n");
    }
    write(c.file, c.text);
    const Outcome r = granary(with_dir(c.command, dir.string()));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(std::string(c.file) + c.line_field + ": key written twice"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
}

}  // namespace
}  // namespace granary::testing
