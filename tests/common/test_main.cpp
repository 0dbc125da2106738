// GoogleTest main that also takes --cases=N, --cases-scale=K and --seed=S for randomized tests.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "test_config.hpp"

namespace snarc::test {
Config& config() {
  static Config c;
  return c;
}
}  // namespace snarc::test

namespace {
// Parse "--name=value" as an unsigned integer; exits with a message on a malformed value.
bool parse_flag(const char* arg, const char* name, std::uint64_t& out) {
  const std::size_t n = std::strlen(name);
  if (std::strncmp(arg, name, n) != 0 || arg[n] != '=') return false;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(arg + n + 1, &end, 10);
  if (end == arg + n + 1 || *end != '\0') {
    std::fprintf(stderr, "error: %s expects an unsigned integer, got '%s'\n", name, arg + n + 1);
    std::exit(2);
  }
  out = v;
  return true;
}
}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  auto& c = snarc::test::config();
  // Environment first (ctest runs each test alone), command line overrides.
  if (const char* env = std::getenv("SNARC_TEST_CASES_SCALE")) c.cases_scale = std::strtoull(env, nullptr, 10);
  if (const char* env = std::getenv("SNARC_TEST_CASES")) c.cases = std::strtoull(env, nullptr, 10);
  if (const char* env = std::getenv("SNARC_TEST_SEED")) c.seed = std::strtoull(env, nullptr, 10);
  for (int i = 1; i < argc; ++i) {
    if (parse_flag(argv[i], "--cases", c.cases) || parse_flag(argv[i], "--cases-scale", c.cases_scale) ||
        parse_flag(argv[i], "--seed", c.seed))
      continue;
    std::fprintf(stderr, "error: unknown argument '%s' (allowed: gtest flags, --cases=N, --cases-scale=K, --seed=S)\n", argv[i]);
    return 2;
  }
  if (c.cases_scale == 0) c.cases_scale = 1;
  return RUN_ALL_TESTS();
}
