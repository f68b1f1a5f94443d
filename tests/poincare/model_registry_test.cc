// What every registered model tells the generic layers about itself is consistent: section
// names match the section's dimension, the trajectory panels name only trajectory columns,
// each column at most once, and a trajectory row has one value per column.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "gaitcont/models.h"

namespace gaitcont {
namespace {

TEST(ModelRegistryTest, EveryModelDescribesItsSectionTrajectoryAndPanels) {
  const std::vector<ModelInfo> models = ListModels();
  ASSERT_GE(models.size(), 3u);
  for (const ModelInfo& info : models) {
    SCOPED_TRACE(info.name);
    auto map = MakeReturnMap(info.name);
    EXPECT_EQ(static_cast<int>(map->section_names().size()), map->dim());
    const std::vector<std::string> cols = map->trajectory_columns();
    const std::set<std::string> known(cols.begin(), cols.end());
    EXPECT_EQ(known.size(), cols.size()) << "a trajectory column is named twice";
    const std::vector<TrajectoryPanel> panels = map->trajectory_panels();
    EXPECT_FALSE(panels.empty());
    std::set<std::string> drawn;
    for (const TrajectoryPanel& p : panels) {
      EXPECT_FALSE(p.title.empty());
      EXPECT_NE(p.ylabel.find('['), std::string::npos) << p.ylabel << ": the label names a unit";
      EXPECT_FALSE(p.columns.empty()) << p.title;
      for (const std::string& c : p.columns) {
        EXPECT_TRUE(known.count(c)) << p.title << " names " << c;
        EXPECT_TRUE(drawn.insert(c).second) << c << " is in two panels";
      }
    }
    std::vector<std::vector<double>> rows;
    const TrajectorySink sink = [&rows](double, const std::vector<double>& row) {
      rows.push_back(row);
    };
    (void)map->SampleStep(map->Embed(map->DefaultStart()), 0.0, 0.0, 0.05, sink);
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows.front().size(), cols.size());
  }
}

}  // namespace
}  // namespace gaitcont
