// The progress line on a terminal: redrawn in place, each time clearing what a longer line
// before it left.
#include "launcher/progress.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace skyweave {
namespace {

std::string contents(std::FILE* f) {
  std::rewind(f);
  std::string text;
  char buf[1024];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
  return text;
}

TEST(Progress, EveryRedrawClearsTheRestOfTheLine) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  {
    Progress progress(2, out, /*terminal=*/true);
    progress.episode_done(1, 200, -12345.67);  // "reward -12345.67": 9 characters more than ...
    progress.episode_done(2, 400, 1.0);        // ... "reward 1.00"
  }
  const std::string text = contents(out);
  std::fclose(out);
  // Two redraws, each "\r...reward R" and ESC[K right after the reward, then the final newline.
  const std::string first = "reward -12345.67\x1b[K", second = "reward 1.00\x1b[K";
  const auto a = text.find(first), b = text.find(second);
  ASSERT_NE(a, std::string::npos) << text;
  ASSERT_NE(b, std::string::npos) << text;
  EXPECT_LT(a, b);
  EXPECT_EQ(text.substr(b + second.size()), "\n");
  EXPECT_EQ(text.rfind("\r[", 0), 0u) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 2) << text;
}

}  // namespace
}  // namespace skyweave
