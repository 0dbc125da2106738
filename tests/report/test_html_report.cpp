// report.html: every number in the page equals the value indices.json holds at its data-path;
// names are escaped; the page needs nothing outside itself.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "html_cells.hpp"
#include "snarc/report/report.hpp"
#include "synthetic_run.hpp"

namespace {

// Six joints, three controllers, one baseline without a certificate.
struct HtmlReport : ::testing::Test {
  snarc::sim::Scenario s = snarc::test::synthetic_scenario();
  std::vector<snarc::sim::RunResult> runs;
  void SetUp() override {
    runs.push_back(snarc::test::synthetic_run("eq29 <b>&\"x\"", 50, 4.0, 1.0));
    runs.push_back(snarc::test::synthetic_run("tanh", 50, 4.0, 2.0));
    runs.push_back(snarc::test::synthetic_run("pd", 50, 4.0, 3.0));
    runs.back().type = "pd";
    runs.back().certified_bound.clear();
  }
};

TEST_F(HtmlReport, EveryNumberEqualsIndicesJson) {
  const std::string page = snarc::report::html_report(s, runs, {});
  const std::size_t checked = snarc::test::expect_cells_equal_json(page, snarc::report::indices_json(s, runs));
  // 8 indices x 2 joints x 3 runs, task 3 x 3, bounds 2 x 2, certified 2, clamps/rejected/t_end 3 x 3.
  EXPECT_EQ(checked, 48u + 9u + 4u + 2u + 9u);
}

TEST_F(HtmlReport, NamesAreEscapedAndNothingExternalIsLoaded) {
  const std::string svg = "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"><text>a</text></svg>";
  const std::string page = snarc::report::html_report(s, runs, {{"fig_eq29.svg", svg}});
  EXPECT_EQ(page.find("<b>&"), std::string::npos);
  EXPECT_NE(page.find("eq29 &lt;b&gt;&amp;&quot;x&quot;"), std::string::npos);
  // The SVG travels percent-encoded (its markup and the ':' of its namespace do not reach the
  // page) and decodes to itself, line breaks as spaces.
  const std::string head = "src=\"data:image/svg+xml,";
  const std::size_t from = page.find(head);
  ASSERT_NE(from, std::string::npos);
  const std::string body = page.substr(from + head.size(), page.find('"', from + head.size()) - from - head.size());
  EXPECT_EQ(body.find_first_of("<>\"&#\n"), std::string::npos) << body;
  std::string decoded;
  for (std::size_t i = 0; i < body.size(); ++i) {
    if (body[i] != '%') {
      decoded += body[i];
      continue;
    }
    decoded += static_cast<char>(std::stoi(body.substr(i + 1, 2), nullptr, 16));
    i += 2;
  }
  std::string want = svg;
  for (char& c : want) c = c == '\n' ? ' ' : c;
  EXPECT_EQ(decoded, want);
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
}

TEST_F(HtmlReport, SvgFiguresReadsOnlySvgFilesAndNamesAMissingOne) {
  EXPECT_TRUE(snarc::report::svg_figures({"a.png", "b.txt"}).empty());
  try {
    snarc::report::svg_figures({"/nonexistent/fig.svg"});
    FAIL() << "no error for a missing figure";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/fig.svg"), std::string::npos);
  }
}

// A name that is not UTF-8 (a model's raw bytes) keeps the page UTF-8: U+FFFD in its place.
TEST_F(HtmlReport, BytesThatAreNotUtf8BecomeTheReplacementCharacter) {
  runs[1].controller = "j\xE9 caf\xC3\xA9";
  const std::string page = snarc::report::html_report(s, runs, {});
  EXPECT_EQ(page.find("j\xE9"), std::string::npos);
  EXPECT_NE(page.find("j\xEF\xBF\xBD caf\xC3\xA9"), std::string::npos);
}

}  // namespace
