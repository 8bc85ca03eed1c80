// The version a build records (scripts/code-version.sh): every built tool prints the one the
// script gives for this checkout (a stale provenance.o once left every tool naming a commit
// days old), and the script follows the code's commits alone, on a scratch repository.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "script_tree.hpp"

namespace fs = std::filesystem;

namespace {

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

class Version : public ScratchDir {};

TEST_F(Version, EveryToolPrintsTheCheckoutsCodeVersion) {
  // Run in the checkout (the tests' working directory), its output kept in the scratch dir.
  const ToolResult script = script_tree::run_in(path(""), "cd " + fs::current_path().string() + " && scripts/code-version.sh");
  ASSERT_EQ(script.exit_code, 0) << script.err;
  const std::string version = trimmed(script.out);
  if (version == "unknown") GTEST_SKIP() << "not a git checkout: the tools record 'unknown'";
  const fs::path bin = script_tree::bin();
  int tools = 0;
  for (const auto& entry : fs::directory_iterator(bin)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("gs-", 0) != 0) continue;
    const ToolResult r = run_tool(name, "--version", path(""));
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
    EXPECT_EQ(r.out, name + " " + version + "\n") << name;
    ++tools;
  }
  EXPECT_GT(tools, 10) << "no gs-* tools in " << bin;
}

class CodeVersionScript : public ScratchDir {
 protected:
  void SetUp() override {
    ScratchDir::SetUp();
    root_ = dir_.string();
    script_tree::copy_in(root_, {"scripts/code-version.sh"});
  }
  // git stops at the scratch dir: a TMPDIR inside some checkout must not make it "a repository".
  ToolResult sh(const std::string& command) const {
    return script_tree::run_in(root_, "GIT_CEILING_DIRECTORIES=" + fs::path(root_).parent_path().string() + " " + command);
  }
  std::string version() const {
    const ToolResult r = sh("scripts/code-version.sh");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return trimmed(r.out);
  }
  void write(const std::string& file, const std::string& text) const {
    fs::create_directories((fs::path(root_) / file).parent_path());
    std::ofstream(fs::path(root_) / file) << text;
  }
  std::string head() const { return trimmed(sh("git rev-parse --short HEAD").out); }
  void commit(const std::string& message) const {
    ASSERT_EQ(sh("git add -A && git -c user.name=t -c user.email=t@t commit -qm '" + message + "'").exit_code, 0);
  }
  std::string root_;
};

TEST_F(CodeVersionScript, FollowsCommitsOfCodeAloneAndMarksUncommittedCode) {
  EXPECT_EQ(version(), "unknown");  // not yet a repository
  ASSERT_EQ(sh("git init -q .").exit_code, 0);
  write("lib/a.cpp", "int a;\n");
  write("Makefile", "all:\n");
  commit("code");
  const std::string code_commit = head();
  EXPECT_EQ(version(), code_commit);

  write("docs/page.md", "text\n");
  write("results/r1/seg.h5", "data\n");
  write("lib/README.md", "what each file holds\n");  // a library's page is docs, not code
  commit("docs and data");
  EXPECT_NE(head(), code_commit);
  EXPECT_EQ(version(), code_commit) << "a commit of docs or data changed the binaries' version";

  write("lib/a.cpp", "int a = 1;\n");
  EXPECT_EQ(version(), code_commit + "-dirty");
  commit("code again");
  EXPECT_EQ(version(), head());

  write("tools/gs-new.cpp", "int main() {}\n");  // untracked code is in the build too
  EXPECT_EQ(version(), head() + "-dirty");
  write("tests/t.cpp", "\n");                     // tests are not in the binaries
  write("lib/NOTES.md", "\n");                    // nor is markdown beside the code
  ASSERT_EQ(sh("rm tools/gs-new.cpp").exit_code, 0);
  EXPECT_EQ(version(), head());
}

}  // namespace
