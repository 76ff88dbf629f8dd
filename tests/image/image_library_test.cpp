// OpenImageIO lives in a module loaded on first use (core/image/image_library.h): a process that
// reads, writes or draws no image never maps it; one that does finds the module beside the
// executable.
#include "core/image/image_library.h"

#include <gtest/gtest.h>
#include <link.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "core/image/image_io.h"
#include "tests/support/process.h"

namespace specula {
namespace {

// True when a shared object whose path contains `name` is mapped into this process.
bool mapped(const char* name) {
  struct Search {
    const char* name;
    bool found;
  } search{name, false};
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        auto* s = static_cast<Search*>(data);
        if (info->dlpi_name != nullptr && std::strstr(info->dlpi_name, s->name) != nullptr)
          s->found = true;
        return 0;
      },
      &search);
  return search.found;
}

// `specula ARGS` with the dynamic loader naming, on stderr, every object it opens.
test::ProcessResult runNamingLibraries(std::vector<std::string> args) {
  args.insert(args.begin(), {"LD_DEBUG=files", SPECULA_BINARY});
  return test::runProcess("/usr/bin/env", args);
}

TEST(ImageLibrary, SpeculaMapsOpenImageIOOnlyOnceItTouchesAnImage) {
  const test::ProcessResult help = runNamingLibraries({"--help"});
  ASSERT_EQ(help.exitCode, 0) << help.err;
  ASSERT_NE(help.err.find("file=libepoxy"), std::string::npos) << "LD_DEBUG names no library";
  EXPECT_EQ(help.err.find("libOpenImageIO"), std::string::npos);
  EXPECT_EQ(help.err.find(imagelib::kModuleFile), std::string::npos);

  const std::string png = test::freshTestDir() + "/grey.png";
  ASSERT_TRUE(writeImage(png, Image(4, 4, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f))).ok());
  const test::ProcessResult compare = runNamingLibraries({"compare", png, png});
  ASSERT_EQ(compare.exitCode, 0) << compare.err;
  EXPECT_NE(compare.err.find(imagelib::kModuleFile), std::string::npos);
  EXPECT_NE(compare.err.find("libOpenImageIO"), std::string::npos);
}

// In a fresh copy of this test process (a thread-safe death test runs the test executable
// again): nothing has OpenImageIO mapped before the first image call, and the module loads then.
TEST(ImageLibrary, ATestProcessLoadsTheModuleOnFirstUse) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        if (mapped("libOpenImageIO") || mapped(imagelib::kModuleFile)) std::_Exit(1);
        const Result<const imagelib::Library*> library = imageLibrary();
        if (!library || (*library)->version != imagelib::kVersion) std::_Exit(2);
        std::_Exit(mapped("libOpenImageIO") && mapped(imagelib::kModuleFile) ? 0 : 3);
      },
      testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace specula
