// `gaitcont figures` and `gaitcont plot`: fresh runs produce valid images of the stated size,
// and the plotted data is the computed gait.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli/cli_test_util.h"

namespace gaitcont {
namespace {

using testing::CliResult;
using testing::PngSize;
using testing::ReadFile;
using testing::RunCli;
using testing::TableOneFile;
using testing::TempDir;

TEST(FiguresCliTest, AllFiguresAreValidImagesOfTheStatedSize) {
  const std::string dir = TempDir("figures");
  const CliResult r = RunCli("figures all --params " + TableOneFile() + " --out " + dir +
                             " --width 640 --height 480");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* stem : {"fig8", "fig9"}) {
    const auto [w, h] = PngSize(dir + "/" + stem + ".png");
    EXPECT_EQ(w, 640u) << stem;
    EXPECT_EQ(h, 480u) << stem;
    const std::string svg = ReadFile(dir + "/" + stem + ".svg");
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("width=\"640\""), std::string::npos) << stem;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << stem;  // written whole
    EXPECT_FALSE(std::filesystem::exists(dir + "/" + stem + ".tmp.svg"));
  }
  // Fig. 10 from a fresh study: one panel per swept parameter at the stated size, and the three
  // side by side.
  for (const char* stem : {"fig10_l_T", "fig10_m_T", "fig10_psi"}) {
    EXPECT_EQ(PngSize(dir + "/" + stem + ".png"), std::make_pair(640u, 480u)) << stem;
    EXPECT_NE(ReadFile(dir + "/" + stem + ".svg").find("</svg>"), std::string::npos) << stem;
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + stem + ".csv")) << stem;
  }
  EXPECT_EQ(PngSize(dir + "/fig10.png"), std::make_pair(3 * 640u, 480u));
  // Legends: Fig. 8's beside its panels with the angles' symbols, Fig. 9's naming the bodies.
  const std::string fig8 = ReadFile(dir + "/fig8.gp");
  EXPECT_NE(fig8.find("set key outside"), std::string::npos);
  EXPECT_NE(fig8.find("title '{/Symbol q}_1'"), std::string::npos) << fig8;
  const std::string fig9 = ReadFile(dir + "/fig9.gp");
  for (const char* body : {"'stance leg'", "'swing leg'", "'torso'"}) {
    EXPECT_NE(fig9.find(body), std::string::npos) << body;
  }
  // Fig. 10 stacked (3x1) from the study just written.
  const std::string stacked = TempDir("figures_stacked");
  ASSERT_EQ(RunCli("figures fig10 --study " + dir + " --layout 3x1 --out " + stacked +
                   " --width 640 --height 480")
                .exit_code,
            0);
  EXPECT_EQ(PngSize(stacked + "/fig10.png"), std::make_pair(640u, 3 * 480u));
  EXPECT_NE(RunCli("figures fig10 --layout 2x2 --out " + stacked).exit_code, 0);
  const std::string gif = ReadFile(dir + "/animation.gif");
  ASSERT_GE(gif.size(), 10u);
  EXPECT_EQ(gif.substr(0, 6), "GIF89a");
  EXPECT_EQ(std::uint8_t(gif[6]) | (std::uint8_t(gif[7]) << 8), 640);
  EXPECT_EQ(std::uint8_t(gif[8]) | (std::uint8_t(gif[9]) << 8), 480);
}

// A model that draws no stick figure: fig9 and the animation are refused before any work,
// and `all` leaves them out.
TEST(FiguresCliTest, AModelWithoutAStickFigureHasFigEightOnly) {
  const std::string dir = TempDir("figures_rimless");
  for (const char* which : {"fig9", "animation"}) {
    const CliResult r =
        RunCli(std::string("figures ") + which + " --model rimless_wheel --out " + dir);
    EXPECT_EQ(r.exit_code, 2) << which << "\n" << r.out;
    EXPECT_NE(r.out.find(std::string(which) + ": model rimless_wheel draws no stick figure"),
              std::string::npos)
        << r.out;
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  const CliResult all = RunCli("figures all --model rimless_wheel --out " + dir);
  ASSERT_EQ(all.exit_code, 0) << all.out;
  EXPECT_NE(all.out.find("fig9 and the animation are left out"), std::string::npos) << all.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/fig8.svg"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/fig9.svg"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/animation.gif"));
}

TEST(FiguresCliTest, FigureEightDataIsTheComputedGait) {
  const std::string dir = TempDir("figures_data");
  ASSERT_EQ(RunCli("gait --params " + TableOneFile() + " --json " + dir + "/g.json").exit_code, 0);
  ASSERT_EQ(
      RunCli("figures fig8 --params " + TableOneFile() + " --out " + dir + " --steps 2").exit_code,
      0);
  const auto j = nlohmann::json::parse(ReadFile(dir + "/g.json"));
  std::istringstream in(ReadFile(dir + "/fig8.dat"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("# t theta1 theta2 theta3 dtheta1 dtheta2 dtheta3 u1 u2 E Xg Zg", 0), 0u)
      << line;
  std::getline(in, line);
  std::istringstream row(line);
  double t, th1, th2, th3, w1, w2;
  row >> t >> th1 >> th2 >> th3 >> w1 >> w2;
  // The data file holds 12 significant digits.
  EXPECT_EQ(t, 0.0);
  EXPECT_NEAR(th1, j["fixed_point"][0].get<double>(), 1e-11);
  EXPECT_NEAR(th2, -j["fixed_point"][0].get<double>(), 1e-11);
  EXPECT_NEAR(w1, j["fixed_point"][1].get<double>(), 1e-11);
  EXPECT_NEAR(w2, j["fixed_point"][2].get<double>(), 1e-11);
  EXPECT_NEAR(th3, 0.5 * (th1 + th2) + j["params"]["psi"].get<double>(), 1e-11);
  // Two steps: the last sample is within one sampling interval of two periods.
  std::string last;
  while (std::getline(in, line)) last = line;
  const double t_last = std::stod(last);
  EXPECT_LE(t_last, 2 * j["period"].get<double>());
  EXPECT_GT(t_last, 2 * j["period"].get<double>() - 0.005 - 1e-9);
}

// One CSV record split at commas outside double quotes.
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> f(1);
  bool q = false;
  for (char c : line) {
    if (c == '"')
      q = !q;
    else if (c == ',' && !q)
      f.emplace_back();
    else
      f.back() += c;
  }
  return f;
}

// The Fig. 10 panels plot exactly the study's gaits: every gait row of the CSV (value, speed)
// is a point of a curve of the data file and nothing else is; every located fold, period
// doubling and branch end of the CSV is a marked event.
TEST(FiguresCliTest, FigureTenDataIsTheStudy) {
  const std::string dir = TempDir("fig10");
  ASSERT_EQ(RunCli("study fig10 --quiet --out " + dir).exit_code, 0);
  const CliResult r =
      RunCli("figures fig10 --study " + dir + " --out " + dir + "/img --width 500 --height 400");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(PngSize(dir + "/img/fig10_psi.png"), std::make_pair(500u, 400u));
  EXPECT_EQ(PngSize(dir + "/img/fig10.png"), std::make_pair(1500u, 400u));
  int unstable_all = 0, bifurcations_all = 0;
  for (const std::string p : {"l_T", "m_T", "psi"}) {
    std::istringstream csv(ReadFile(dir + "/fig10_" + p + ".csv"));
    std::string line;
    std::getline(csv, line);
    const std::vector<std::string> head = Fields(line);
    auto col = [&head](const std::string& n) {
      return static_cast<std::size_t>(std::find(head.begin(), head.end(), n) - head.begin());
    };
    std::multiset<std::pair<double, double>> gaits, events, ends;
    int stable = 0, unstable = 0, bifurcations = 0;
    while (std::getline(csv, line)) {
      const auto f = Fields(line);
      ASSERT_EQ(f.size(), head.size()) << line;
      if (f[col("speed")].empty()) continue;
      const std::pair<double, double> v{std::stod(f[col("value")]), std::stod(f[col("speed")])};
      const std::string ev = f[col("event")];
      if (ev.empty()) {
        gaits.insert(v);
        (f[col("stable")] == "1" ? stable : unstable)++;
      } else if (ev == "end") {
        ends.insert(v);  // an interval end: on the curve, not marked
      } else {
        events.insert(v);
        bifurcations += ev == "fold" || ev == "period_doubling" || ev == "neimark_sacker";
      }
    }
    // Every panel has stable gaits and marked events (a bifurcation or a physical end); the
    // unstable parts and the bifurcations are checked over the study below.
    EXPECT_GT(stable, 20) << p;
    EXPECT_FALSE(events.empty()) << p;
    unstable_all += unstable;
    bifurcations_all += bifurcations;
    std::istringstream dat(ReadFile(dir + "/img/fig10_" + p + ".dat"));
    std::multiset<std::pair<double, double>> plotted, marked;
    bool in_events = false;
    while (std::getline(dat, line)) {
      if (line.rfind("# event", 0) == 0) in_events = true;
      if (line.empty() || line[0] == '#') continue;
      std::istringstream row(line);
      std::pair<double, double> v;
      row >> v.first >> v.second;
      (in_events ? marked : plotted).insert(v);
    }
    EXPECT_EQ(marked, events) << p;
    // A point is drawn twice where a curve changes style (ends one run, starts the next);
    // event rows join runs. So the distinct plotted points are the gaits and events.
    std::set<std::pair<double, double>> distinct(plotted.begin(), plotted.end());
    std::set<std::pair<double, double>> expected(gaits.begin(), gaits.end());
    expected.insert(events.begin(), events.end());
    expected.insert(ends.begin(), ends.end());
    for (const auto& v : distinct)
      EXPECT_TRUE(expected.count(v)) << p << " plots " << v.first << ", " << v.second;
    for (const auto& v : gaits)
      EXPECT_TRUE(distinct.count(v)) << p << " misses " << v.first << ", " << v.second;
  }
  EXPECT_GT(unstable_all, 0);
  EXPECT_GT(bifurcations_all, 0);
  // The legend names the marked kinds.
  const std::string gp = ReadFile(dir + "/img/fig10_psi.gp");
  EXPECT_NE(gp.find("title 'fold'"), std::string::npos);
  EXPECT_NE(gp.find("title 'no heel strike'"), std::string::npos);
  EXPECT_NE(gp.find("unstable (dashed)"), std::string::npos);
  // Bad input: a directory without the study, a model the study is not of.
  const CliResult missing = RunCli("figures fig10 --study " + dir + "/img --out " + dir + "/x");
  EXPECT_EQ(missing.exit_code, 2) << missing.out;
  EXPECT_NE(missing.out.find("--study"), std::string::npos) << missing.out;
  EXPECT_EQ(RunCli("figures fig10 --model rimless_wheel --out " + dir + "/x").exit_code, 2);
}

// `figures scan` draws a scan CSV as heat maps of the stated size.
TEST(FiguresCliTest, ScanHeatMaps) {
  const std::string dir = TempDir("figures_scan");
  ASSERT_EQ(
      RunCli("scan --quiet --grid psi=-0.1:0.05:4,R=0.2:0.4:3 --csv " + dir + "/m.csv").exit_code,
      0);
  const CliResult r =
      RunCli("figures scan --csv " + dir + "/m.csv --out " + dir + "/img --width 400 --height 300");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* stem : {"m_speed", "m_max_multiplier"}) {
    EXPECT_EQ(PngSize(dir + "/img/" + stem + ".png"), std::make_pair(400u, 300u)) << stem;
    EXPECT_NE(ReadFile(dir + "/img/" + stem + ".svg").find("</svg>"), std::string::npos) << stem;
  }
  EXPECT_EQ(RunCli("figures scan --out " + dir + "/img").exit_code, 2);
  EXPECT_EQ(RunCli("figures fig8 --csv " + dir + "/m.csv").exit_code, 2);
}

// A basin map marks the gait's z*, tells the ways of failing apart and names the coordinate
// held at z*.
TEST(FiguresCliTest, BasinMapMarksTheGaitAndTheFailures) {
  const std::string dir = TempDir("figures_basin");
  const CliResult r =
      RunCli("scan --quiet --what basin --grid theta1=-0.45:-0.1:6,thetadot1=0.4:1.3:6 --csv " +
             dir + "/b.csv --figures " + dir + "/img");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string csv = ReadFile(dir + "/b.csv");
  const std::string gp = ReadFile(dir + "/img/b_steps.gp");
  EXPECT_NE(gp.find("'the gait''s z*'"), std::string::npos) << gp;  // gnuplot doubles the quote
  EXPECT_NE(gp.find("the other coordinates held at z*: d{/Symbol q}_2/dt = "), std::string::npos)
      << gp;
  for (const auto& [status, legend] :
       {std::pair{",fall,", "'falls'"}, {",singularity,", "'controller singularity'"}}) {
    EXPECT_EQ(csv.find(status) != std::string::npos, gp.find(legend) != std::string::npos)
        << status;
  }
  EXPECT_NE(gp.find("'controller singularity'"), std::string::npos) << csv;
}

TEST(FiguresCliTest, PlotDrawsAnyCsvAndRefusesUnknownColumns) {
  const std::string dir = TempDir("plot");
  ASSERT_EQ(RunCli("simulate --steps 2 --csv " + dir + "/w.csv").exit_code, 0);
  const CliResult ok =
      RunCli("plot " + dir + "/w.csv --x t --y theta1,theta2 --out " + dir + "/p.svg");
  ASSERT_EQ(ok.exit_code, 0) << ok.out;
  EXPECT_NE(ReadFile(dir + "/p.svg").find("</svg>"), std::string::npos);
  const CliResult png =
      RunCli("plot " + dir + "/w.csv --x t --y E --out " + dir + "/p.png --width 300 --height 200");
  ASSERT_EQ(png.exit_code, 0) << png.out;
  EXPECT_EQ(PngSize(dir + "/p.png"), std::make_pair(300u, 200u));
  const CliResult bad = RunCli("plot " + dir + "/w.csv --x t --y nosuch --out " + dir + "/q.svg");
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_NE(bad.out.find("nosuch"), std::string::npos);
  EXPECT_EQ(RunCli("plot " + dir + "/w.csv --x t --y E --out " + dir + "/q.pdf").exit_code, 2);
  EXPECT_EQ(RunCli("figures fig8 --out " + dir + " --width 5").exit_code, 2);
}

TEST(FiguresCliTest, PlotRefusesAHeaderOnlyCsvAndEscapesTheFilesBytes) {
  const std::string dir = TempDir("plot_bad_csv");
  {
    std::ofstream(dir + "/header.csv") << "a,b\n";
    std::ofstream(dir + "/escape.csv") << "a\x1b[31mRED\x07,b\n1,2\n";
  }
  const CliResult empty = RunCli("plot " + dir + "/header.csv --x a --y b --out " + dir + "/p.svg");
  EXPECT_EQ(empty.exit_code, 2) << empty.out;
  EXPECT_NE(empty.out.find("has no data rows"), std::string::npos) << empty.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/p.svg"));
  // A column name with ESC and BEL in it: echoed as escapes, never as the raw bytes.
  const CliResult esc =
      RunCli("plot " + dir + "/escape.csv --x nosuch --y b --out " + dir + "/p.svg");
  EXPECT_EQ(esc.exit_code, 2) << esc.out;
  EXPECT_EQ(esc.out.find('\x1b'), std::string::npos) << esc.out;
  EXPECT_EQ(esc.out.find('\x07'), std::string::npos) << esc.out;
  EXPECT_NE(esc.out.find("a\\x1b[31mRED\\x07"), std::string::npos) << esc.out;
}

// A continuation CSV: one curve per branch, the period-2 branch named as such, the continued
// parameter with its unit on the x axis, and absolute paths in the script.
TEST(FiguresCliTest, PlotTellsBranchesApartAndLabelsAxesWithUnits) {
  const std::string dir = TempDir("plot_branches");
  ASSERT_EQ(
      RunCli("continue --param l_T --from 0.6 --to 0.8 --period2 --quiet --csv " + dir + "/b.csv")
          .exit_code,
      0);
  const CliResult r = RunCli("plot " + dir + "/b.csv --x value --y speed --out " + dir + "/b.svg");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string gp = ReadFile(dir + "/b.svg.gp");
  EXPECT_NE(gp.find("set xlabel 'l_{T} [m]'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set ylabel 'speed [m/s]'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("(period 2)"), std::string::npos) << gp;
  EXPECT_NE(gp.find("strcol(1)eq'1'"), std::string::npos) << gp;  // the second branch's rows
  EXPECT_NE(gp.find("plot '" + dir + "/b.csv'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set output '" + dir + "/b.tmp.svg'"), std::string::npos) << gp;
}

}  // namespace
}  // namespace gaitcont
