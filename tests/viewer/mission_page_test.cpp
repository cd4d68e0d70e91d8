#include "viewer/mission_page.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "viewer_fixture.h"

namespace rescueplan::viewer {
namespace {

using viewer_testing::mission;
using viewer_testing::speed_plan;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// The text between the data block's opening tag and the next "</script>".
std::string data_block(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"mission-data\">";
  const std::size_t from = page.find(open);
  EXPECT_NE(from, std::string::npos);
  const std::size_t start = from + open.size();
  return page.substr(start, page.find("</script>", start) - start);
}

TEST(JsonForScript, NoStringCanEndTheBlockAndTheStringsReadBack) {
  const std::string hostile = "</script><script>alert(1)</script><!-- & -->";
  const nlohmann::ordered_json data = {{"id", hostile}, {"nested", {{"x", "a</SCRIPT >b"}}}};
  const std::string text = json_for_script(data);
  EXPECT_EQ(text.find('<'), std::string::npos) << text;
  EXPECT_EQ(text.find('>'), std::string::npos) << text;
  EXPECT_EQ(text.find('&'), std::string::npos) << text;
  EXPECT_EQ(nlohmann::ordered_json::parse(text), data);
}

TEST(JsonForScript, InvalidUtf8IsReplacedNotThrown) {
  const nlohmann::ordered_json data = {{"id", std::string("T\xff")}};
  EXPECT_NO_THROW(json_for_script(data));
}

TEST(MissionPage, IsOneFileThatLoadsNothing) {
  const std::string page = mission_page(mission(), speed_plan());
  EXPECT_TRUE(page.starts_with("<!DOCTYPE html>"));
  // Exactly the two inline blocks, the data and the script, and nothing fetched by src or href.
  EXPECT_EQ(count(page, "<script"), 2u);
  EXPECT_EQ(count(page, "</script>"), 2u);
  EXPECT_EQ(count(page, "</style>"), 1u);
  const std::regex fetches(R"((src|href)\s*=|<link|@import|url\(|https?://(?!www\.w3\.org/2000/svg))",
                           std::regex::icase | std::regex::ECMAScript);
  std::smatch m;
  EXPECT_FALSE(std::regex_search(page, m, fetches)) << "found " << m.str();
  for (const char* placeholder : {"{{TITLE}}", "{{STYLE}}", "{{SCRIPT}}", "{{DATA}}"})
    EXPECT_EQ(page.find(placeholder), std::string::npos) << placeholder;
}

std::string source(const std::string& name) {
  std::ifstream in(std::string(RESCUEPLAN_PROJECT_DIR) + "/viewer/" + name, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The build embeds the page's sources byte for byte (viewer/embed_assets.cmake cuts them into literals).
TEST(MissionPage, InlinesTheScriptAndStyleExactlyAsInViewer) {
  const std::string page = mission_page(mission(), speed_plan());
  for (const char* name : {"viewer.js", "viewer.css"}) {
    const std::string text = source(name);
    ASSERT_GT(text.size(), 1000u) << name;
    EXPECT_NE(page.find("\n" + text + "\n"), std::string::npos) << name << " is not inlined whole";
  }
}

TEST(MissionPage, DataBlockHoldsTheScenarioAndEveryRoute) {
  const Instance instance = mission();
  const Plan plan = speed_plan();
  const auto data = nlohmann::ordered_json::parse(data_block(mission_page(instance, plan)));
  EXPECT_EQ(data["scenario"]["name"], instance.name());
  EXPECT_EQ(data["scenario"]["tasks"].size(), instance.num_tasks());
  EXPECT_EQ(data["scenario"]["obstacles"].size(), instance.obstacles().size());
  ASSERT_EQ(data["routes"].size(), plan.routes.size());
  for (std::size_t k = 0; k < plan.routes.size(); ++k) {
    EXPECT_EQ(data["routes"][k]["vehicle"], plan.routes[k].vehicle);
    EXPECT_EQ(data["routes"][k]["timing"], "cruise speed");
    // The recomputed arrivals are the plan's (solve wrote them), to the millisecond the page keeps.
    ASSERT_TRUE(plan.routes[k].arrivals);
    for (std::size_t i = 0; i < plan.routes[k].tasks.size(); ++i)
      EXPECT_NEAR(data["routes"][k]["arrivals"][i].get<double>(), (*plan.routes[k].arrivals)[i], 1e-3);
  }
  EXPECT_TRUE(data["validation"]["valid"].get<bool>());
}

TEST(MissionPage, HostileNamesStayText) {
  Instance::Data d = mission().data();
  d.name = "<b>x</b>";
  d.tasks[0].id = "</script><script>alert(1)</script>";
  const Instance instance(d);
  Plan plan = speed_plan();
  plan.scenario = d.name;
  for (Route& r : plan.routes) {
    for (std::string& id : r.tasks)
      if (id == "T1") id = d.tasks[0].id;
    for (auto& sortie : r.sorties)
      for (std::string& id : sortie)
        if (id == "T1") id = d.tasks[0].id;
  }
  const std::string page = mission_page(instance, plan);
  EXPECT_EQ(count(page, "</script>"), 2u);
  EXPECT_NE(page.find("<title>rescueplan: &lt;b&gt;x&lt;/b&gt; (feasible)</title>"), std::string::npos);
  const auto data = nlohmann::ordered_json::parse(data_block(page));
  EXPECT_EQ(data["scenario"]["tasks"][0]["id"], d.tasks[0].id);
}

}  // namespace
}  // namespace rescueplan::viewer
