// granary scene generate|info|render as a user meets them.
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace {

using namespace granary::testing;

using CliSceneTest = CliTest;

TEST_F(CliSceneTest, GenerateWritesMeshAndLabelsThatInfoReads) {
  const Outcome g = granary("scene generate warehouse-equipment -o " + path("eq.ply"));
  ASSERT_EQ(g.exit_code, 0) << g.err;
  EXPECT_TRUE(fs::exists(path("eq.ply")));
  EXPECT_TRUE(fs::exists(path("eq.ply.labels")));
  EXPECT_NE(slurp(path("eq.ply")).find("property int granary_class"), std::string::npos);
  const Outcome i = granary("scene info " + path("eq.ply"));
  ASSERT_EQ(i.exit_code, 0) << i.err;
  EXPECT_NE(i.out.find("labels:       face properties"), std::string::npos) << i.out;
  EXPECT_NE(i.out.find("grain            1152.0"), std::string::npos) << i.out;  // 48 x 24 m
  EXPECT_NE(i.out.find("degenerate faces:   0"), std::string::npos) << i.out;
  const Outcome o = granary("scene generate silo -o " + path("silo.obj"));
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const Outcome oi = granary("scene info " + path("silo.obj") + " --labels " + path("silo.obj.labels"));
  ASSERT_EQ(oi.exit_code, 0) << oi.err;
  EXPECT_NE(oi.out.find("labels:       label file"), std::string::npos) << oi.out;
  // An output that cannot be written is a failure (1), not bad input, and still one line.
  const Outcome w = granary("scene generate silo -o " + path("no/such/dir/silo.obj"));
  EXPECT_EQ(w.exit_code, 1) << w.err;
  EXPECT_EQ(lines(w.err), 1) << w.err;
}

TEST_F(CliSceneTest, InfoReportsWhatIsWrongWithAMesh) {
  std::ofstream(path("bad.obj")) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\nf 1 2 5\n";
  const Outcome r = granary("scene info " + path("bad.obj"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("triangles:    1 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("NaN vertices:       1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("degenerate faces:   1 (removed)"), std::string::npos) << r.out;
}

TEST_F(CliSceneTest, RenderWritesAPng) {
  const Outcome r = granary("scene render corridor -o " + path("c.png") + " --view top --width 64 --height 40");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(path("c.png")).substr(1, 3), "PNG");
}

TEST_F(CliSceneTest, BadInputIsOneLineAndExitTwo) {
  std::ofstream(path("empty.stl")) << "";
  for (const std::string& args : std::vector<std::string>{
           "scene info " + path("empty.stl"), "scene info " + path("missing.ply"),
           "scene render barn -o " + path("x.png"), "scene render silo -o " + path("x.png") + " --view front",
           "scene generate silo -o " + path("x.stl"), "scene generate silo --unit mm -o " + path("x.ply"),
           "scene info silo --unit yard"}) {
    const Outcome r = granary(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
  }
  EXPECT_NE(granary("scene info " + path("empty.stl")).err.find(path("empty.stl") + ": the mesh file is empty"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(CliSceneTest, RunInAUserMeshWarnsAboutRepairs) {
  // A preset written out, then a face on a NaN vertex added: run as the experiment's scene by path.
  ASSERT_EQ(granary("scene generate warehouse-equipment -o " + path("hall.obj")).exit_code, 0);
  std::size_t vertices = 0;
  {
    std::ifstream in(path("hall.obj"));
    for (std::string line; std::getline(in, line);) vertices += line.rfind("v ", 0) == 0;
  }
  std::ofstream(path("hall.obj"), std::ios::app) << "v nan 0 0\nf 1 2 " << vertices + 1 << "\n";
  std::ofstream(path("exp.yaml")) << "scene:\n  path: hall.obj\npipeline:\n  methods: [gicp]\n";
  const Outcome r = granary("run " + path("exp.yaml") + " --out " + path("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: " + path("hall.obj") + ": 1 vertices with NaN"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(path("out/report.json")));
}

}  // namespace
