#ifndef ANTENNA_IO_PLOTS_H_
#define ANTENNA_IO_PLOTS_H_

// Plots of a job's CSV time histories as PNG and SVG, drawn by gnuplot
// (headless pngcairo and svg terminals). Each job kind brings its specs
// (jobs/*_kind.cc); this draws them.

#include <limits>
#include <string>
#include <vector>

namespace antenna {

class CleanupRegistry;

struct PlotSeries {
  int column = 0;        ///< 1-based CSV column
  double scale = 1.0;    ///< e.g. 1e6 for microradians
  std::string label;
  bool dashed = false;
  bool steps = false;    ///< a histogram: steps through the bin centres
};

struct PlotSpec {
  std::string stem;      ///< file name without extension
  std::string title;     ///< with the report's diagram number
  std::string ylabel;
  std::vector<PlotSeries> series;
  int x_column = 1;                 ///< 1-based CSV column of the abscissa
  std::string xlabel = "time [s]";
  /// The table of this plot ("": the job's plot table).
  std::string csv{};
  bool log_x = false;  ///< logarithmic abscissa (Bode plots)
  bool log_y = false;  ///< logarithmic ordinate (a pointing error; the values must be positive)
  /// A curve in the plane: equal scales on both axes, inside the fixed
  /// ranges below (Nyquist: the region around -1).
  bool parametric = false;
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;  ///< parametric: the ranges
};

/// Writes STEM.png and STEM.svg into `directory` (a job's staging folder)
/// for each spec, from the CSV `csv_name` there. gnuplot is started without
/// a shell (fork and execv of the gnuplot on PATH, working directory
/// `directory`, the script on its standard input, dying with this process),
/// registered with `cleanup` while it runs. Each file is checked whole
/// (a PNG ends with its IEND chunk, an SVG with </svg>, both flushed to the
/// disk). Throws std::runtime_error with the reason and gnuplot's first
/// error line if gnuplot fails or leaves a file missing or cut off; after
/// `time_left_s` seconds (infinity: no limit) gnuplot is killed, its files
/// are removed and TimeLimitReached is thrown.
void RenderPlots(const std::string& directory, const std::string& csv_name, const std::string& title_prefix,
                 const std::vector<PlotSpec>& plots, CleanupRegistry* cleanup,
                 double time_left_s = std::numeric_limits<double>::infinity());

}  // namespace antenna

#endif  // ANTENNA_IO_PLOTS_H_
