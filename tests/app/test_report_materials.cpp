// What a run rests on travels with it (issue 16): run.h5 keeps each division's material, its
// macroscopic properties as calibrated and the micro-parameters the run used (after adapting
// them to the packing and disc size), and the report shows them in a Materials table beside the
// warnings and the facts.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "app/scenario.hpp"
#include "h5/file.hpp"
#include "scratch_dir.hpp"

using namespace mdem;

using test::read_text;

TEST(ReportMaterials, RunFileKeepsTheMaterialsAndTheReportShowsThem) {
  test::ScratchDir dir;
  const std::string scenario = std::string(MDEM_SOURCE_DIR) + "/scenarios/rc-pier-elcentro.yaml";
  const std::string run = (dir / "run.h5").string(), report = (dir / "report").string();
  const std::string quiet = " > " + (dir / "out.txt").string() + " 2> " + (dir / "err.txt").string();
  ASSERT_EQ(std::system((std::string(MDEM_BINARY) + " run " + scenario + " --duration 0.002 -q -o " + run + quiet).c_str()), 0)
      << read_text(dir / "err.txt");
  ASSERT_EQ(std::system((std::string(MDEM_BINARY) + " report " + run + " --no-pdf --no-animation -o " + report + quiet).c_str()), 0)
      << read_text(dir / "err.txt");

  // The micro-parameters in run.h5 are the ones the model ran with, division by division.
  const app::Scenario sc = app::load_scenario(scenario);
  h5::File f(run, h5::File::Mode::read);
  const std::vector<double> kn = f.read<double>("/divisions/micro/kn_pore");
  const std::vector<double> cohesion = f.read<double>("/divisions/micro/cohesion");
  ASSERT_EQ(kn.size(), sc.model.materials.size());
  for (std::size_t d = 0; d < kn.size(); ++d) {
    EXPECT_EQ(kn[d], sc.model.materials[d].kn_pore) << d;
    EXPECT_EQ(cohesion[d], sc.model.materials[d].cohesion) << d;
  }
  const std::vector<std::string> names = f.read_strings("/divisions/material");
  const std::vector<std::string> props = f.read_strings("/divisions/properties");
  ASSERT_EQ(names, sc.material_names);
  ASSERT_EQ(props.size(), names.size());
  EXPECT_EQ(props[0].rfind("C30/37: E 33 GPa", 0), 0u) << props[0];
  EXPECT_NE(props[0].find("f_t 2.81 MPa"), std::string::npos) << props[0];
  EXPECT_NE(props[0].find("(measured in its virtual tests)"), std::string::npos) << props[0];

  const std::string html = read_text(std::filesystem::path(report) / "report.html");
  const auto table = html.find("<h2 id=\"materials\">Materials</h2>");
  ASSERT_NE(table, std::string::npos);
  const std::string rows = html.substr(table, html.find("</table>", table) - table);
  EXPECT_NE(rows.find("concrete with bars"), std::string::npos);
  EXPECT_NE(rows.find("f_t 2.81 MPa"), std::string::npos);
  EXPECT_NE(rows.find("cap (concrete, rigid)"), std::string::npos);
  // The facts of the run (the bars, the deck, the record as read) are in the Notes.
  EXPECT_NE(html.find("The model: reinforcement: "), std::string::npos);
  EXPECT_NE(html.find("The model: deck: a rigid cap"), std::string::npos);
}
