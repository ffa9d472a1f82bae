#include <filesystem>

#include <gtest/gtest.h>

#include "platform/ShaderSource.h"
#include "render/Shader.h"

namespace td {
namespace {

using platform::Api;
using platform::ShaderStage;

TEST(ShaderSource, DesktopPrologueIsVersion420Core) {
  const std::string s = platform::assembleShader(Api::GL, ShaderStage::Fragment, {"TD_TEXTURED"},
                                                 "void main() {}\n");
  EXPECT_EQ(s.rfind("#version 420 core\n", 0), 0u) << s;
  EXPECT_NE(s.find("#define TD_TEXTURED 1\n"), std::string::npos);
  EXPECT_NE(s.find("#define TD_FRAGMENT 1\n"), std::string::npos);
  EXPECT_EQ(s.find("precision"), std::string::npos);
  // The body follows `#line 1`, so driver line numbers are body line numbers.
  EXPECT_NE(s.find("#line 1\nvoid main() {}\n"), std::string::npos);
}

TEST(ShaderSource, DefinesWithAValueKeepTheValue) {
  const std::string s = platform::assembleShader(Api::GLES, ShaderStage::Fragment,
                                                 {"TD_LIGHT_COUNT=3", "TD_SSAO"}, "void main() {}\n");
  EXPECT_NE(s.find("#define TD_LIGHT_COUNT 3\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#define TD_SSAO 1\n"), std::string::npos) << s;
}

TEST(ShaderSource, EsPrologueIsVersion300EsWithHighPrecision) {
  for (Api api : {Api::GLES, Api::WebGL2}) {
    const std::string s = platform::assembleShader(api, ShaderStage::Vertex, {}, "x\n");
    EXPECT_EQ(s.rfind("#version 300 es\n", 0), 0u) << s;
    EXPECT_NE(s.find("precision highp float;"), std::string::npos);
    EXPECT_NE(s.find("#define TD_GLES 1"), std::string::npos);
  }
}

TEST(ShaderSource, EveryShaderBodyHasNoVersionLine) {
  // One source per shader: the prologue is the platform's, never the file's.
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(platform::shaderDirectory())) {
    const std::string name = entry.path().filename().string();
    ++count;
    std::string body;
    FILE* f = std::fopen(entry.path().c_str(), "rb");
    ASSERT_NE(f, nullptr) << name;
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) body.append(buf, n);
    std::fclose(f);
    EXPECT_EQ(body.find("#version"), std::string::npos) << name;
  }
  EXPECT_GE(count, 12);
}

TEST(ShaderSource, IncludesExpandWithLineDirectives) {
  std::string out, error;
  std::vector<std::string> files;
  ASSERT_TRUE(expandIncludes(platform::shaderDirectory(), "x.frag",
                             "a\n#include \"common.glsl\"\nb\n", out, files, error))
      << error;
  EXPECT_EQ(files, (std::vector<std::string>{"x.frag", "common.glsl", "frame.glsl"}));  // common includes frame
  EXPECT_NE(out.find("#line 1 1\n"), std::string::npos);
  EXPECT_NE(out.find("#line 3 0\nb\n"), std::string::npos);
  EXPECT_NE(out.find("td_outputColor"), std::string::npos);
}

TEST(ShaderSource, MissingIncludeNamesFileAndLine) {
  std::string out, error;
  std::vector<std::string> files;
  EXPECT_FALSE(expandIncludes(platform::shaderDirectory(), "y.frag",
                              "a\n\n#include \"nope.glsl\"\n", out, files, error));
  EXPECT_EQ(error.rfind("y.frag:3: cannot open shader", 0), 0u) << error;
}

TEST(ShaderSource, ErrorReportQuotesTheNumberedFaultyLine) {
  const std::string full =
      "#version 300 es\n#line 1\nvoid main() {\n  gl_FragColor = vec4(1);\n  oops;\n}\n";
  const std::string report =
      formatShaderError("basic+TD_TEXTURED", "fragment", "0:3(3): error: `oops' undeclared", full,
                        {"basic.frag"});
  EXPECT_NE(report.find("shader 'basic+TD_TEXTURED': fragment stage failed"), std::string::npos)
      << report;
  EXPECT_NE(report.find("`oops' undeclared"), std::string::npos) << report;
  EXPECT_NE(report.find("in basic.frag"), std::string::npos) << report;
  EXPECT_NE(report.find(">   3 |   oops;"), std::string::npos) << report;
  EXPECT_NE(report.find("    2 |   gl_FragColor"), std::string::npos) << report;
}

}  // namespace
}  // namespace td
