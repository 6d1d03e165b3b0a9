#pragma once
// The layout every table of a bench summary shares: one block per altitude, the planners as
// columns (in the order they first appear), the GU counts as rows.
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace uavvlc {

/// What a summary table shows: which summary rows it takes, its title (followed by
/// ", h = <altitude> m"), the width of a planner's column, and the text of one cell from its
/// summary row (nullptr where the sweep has no row for that planner, I and altitude).
struct SummaryTable {
  std::string title;
  int column_width = 24;
  std::function<bool(const nlohmann::json&)> takes = [](const nlohmann::json&) { return true; };
  std::function<std::string(const nlohmann::json*)> cell;
};

/// The table's blocks, each ended by a blank line; empty when no summary row is taken.
std::string format_summary_table(const nlohmann::json& summary, const SummaryTable& table);

}  // namespace uavvlc
