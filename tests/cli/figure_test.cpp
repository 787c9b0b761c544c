// End-to-end tests of `kosei-cli figure`: the SVG it writes for the demo pair, its refusal to
// replace an input, and its usage errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/test_data.h"
#include "tests/support/xml_check.h"

namespace kosei {
namespace {

namespace fs = std::filesystem;

using testing::CliRun;
using testing::quoted;

// The demo pair written by `kosei-cli demo` into a fresh directory: "A B" quoted.
struct DemoFiles {
  fs::path dir, a, b;
  std::string inputs() const { return quoted(a) + " " + quoted(b); }
};

DemoFiles demo_files(const std::string& tag) {
  DemoFiles d;
  d.dir = testing::temp_dir(tag);
  const CliRun r = testing::run_cli("demo -o " + quoted(d.dir));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  d.a = d.dir / "performer-a.bvh";
  d.b = d.dir / "performer-b.bvh";
  return d;
}

TEST(CliFigure, WritesAnSvgOfTheDemoPair) {
  const DemoFiles d = demo_files("cli-figure");
  const fs::path out = d.dir / "figure.svg";
  const CliRun r = testing::run_cli("figure " + d.inputs() + " --title 'Demo <pair> & co' " +
                                    "--width 1200 --height 800 -o " + quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("wrote " + out.string()), std::string::npos) << r.err;
  const std::string svg = testing::file_bytes(out);
  testing::XmlParser parser(svg);
  auto root = parser.parse();
  ASSERT_TRUE(root.has_value()) << parser.error();
  EXPECT_EQ(root->name, "svg");
  EXPECT_EQ(root->attribute("viewBox"), "0 0 1200 800");
  EXPECT_EQ(root->children.at(0).text, "Demo <pair> & co");
  EXPECT_GE(root->with_class("gaussian").size(), 5u);
  EXPECT_EQ(root->with_class("dtw-path").size(), 1u);
  for (const char* id : {"speed-0", "speed-1", "mixture", "dtw", "legend"})
    EXPECT_NE(root->with_id(id), nullptr) << id;
  // No temporary file is left beside the figure.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(d.dir)) files += entry.is_regular_file();
  EXPECT_EQ(files, 4);  // the demo's two BVH files, its ground truth, the figure
}

TEST(CliFigure, RefusesToOverwriteAnInput) {
  const DemoFiles d = demo_files("cli-figure-input");
  const std::string before = testing::file_bytes(d.b);
  const std::string other_spelling = (d.dir / "." / "performer-b.bvh").string();
  const CliRun r = testing::run_cli("figure " + d.inputs() + " -o " + quoted(other_spelling));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("refusing to overwrite an input file"), std::string::npos) << r.err;
  EXPECT_EQ(testing::file_bytes(d.b), before);
}

TEST(CliFigure, ReportsBadOptions) {
  const DemoFiles d = demo_files("cli-figure-usage");
  const std::string out = quoted(d.dir / "f.svg");
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {d.inputs() + " --width wide -o " + out,
       "--width needs a number of pixels from 480 to 20000, got 'wide'"},
      {d.inputs() + " --height 10 -o " + out,
       "--height needs a number of pixels from 360 to 20000, got '10'"},
      {d.inputs() + " --colour red -o " + out, "unknown option '--colour'"},
      {d.inputs(), "figure needs an output file: -o OUT.svg"},
      {d.inputs() + " -o " + quoted(d.dir / "f.png"),
       (d.dir / "f.png").string() + ": the output must be an .svg file"},
      {quoted(d.a) + " -o " + out, "figure needs at least two files"},
      {d.inputs() + " --reference 2 -o " + out, "--reference needs a performer index from 0 to 1"},
  };
  for (const Case& c : cases) {
    const CliRun r = testing::run_cli("figure " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find("kosei-cli: " + c.message), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("usage: kosei-cli figure"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(d.dir / "f.svg"));
  const CliRun missing =
      testing::run_cli("figure " + quoted(d.a) + " " + quoted(d.dir / "none.bvh") + " -o " + out);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("none.bvh"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace kosei
