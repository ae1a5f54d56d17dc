#ifndef ANTENNA_IO_PLOTS_H_
#define ANTENNA_IO_PLOTS_H_

// Plots of a job's CSV time histories as PNG and SVG, drawn by gnuplot
// (headless pngcairo and svg terminals), the report's diagrams.

#include <string>
#include <vector>

namespace antenna {

struct PlotSeries {
  int column = 0;        ///< 1-based CSV column
  double scale = 1.0;    ///< e.g. 1e6 for microradians
  std::string label;
  bool dashed = false;
};

struct PlotSpec {
  std::string stem;      ///< file name without extension
  std::string title;     ///< with the report's diagram number
  std::string ylabel;
  std::vector<PlotSeries> series;
};

/// The report's diagrams for each job kind ("maneuver", "response").
std::vector<PlotSpec> StandardPlots(const std::string& job_kind);

/// Writes STEM.png and STEM.svg into `directory` for each spec, from the CSV
/// `csv_name` there (header line skipped). Renders into a temporary
/// directory first and renames, so a failure leaves no partial plot.
/// Throws std::runtime_error if gnuplot fails or is missing.
void RenderPlots(const std::string& directory, const std::string& csv_name,
                 const std::string& title_prefix, const std::vector<PlotSpec>& plots);

}  // namespace antenna

#endif  // ANTENNA_IO_PLOTS_H_
