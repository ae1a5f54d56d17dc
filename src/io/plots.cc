#include "io/plots.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/output_files.h"

namespace antenna {

std::vector<PlotSpec> StandardPlots(const std::string& kind) {
  const double urad = 1e6;
  if (kind == "maneuver") {
    // Columns of ManeuverCsv: 1 t, 2-5 th1..th4, 6-9 rates, 10 torque,
    // 11 alpha, 12 alpha', 13 E, 14 TE', 15 Fx, 16 Fy, 17 M, 18 M1, 19 M2,
    // 20-22 static th1, th2, th4.
    return {
        {"theta1", "Diagrams 3.1 / 3.32: Theta1, dynamic and static", "Theta1 [urad]",
         {{2, urad, "dynamic"}, {20, urad, "static (G_FORCES)", true}}},
        {"theta2", "Diagrams 3.2 / 3.33: Theta2, dynamic and static", "Theta2 [urad]",
         {{3, urad, "dynamic"}, {21, urad, "static (G_FORCES)", true}}},
        {"theta3", "Diagram 3.3: Theta3 and the rigid pitch angle alpha", "angle [rad]",
         {{4, 1.0, "Theta3"}, {11, 1.0, "alpha (3.1)", true}}},
        {"theta3_rate", "Diagram 3.4: angular velocity Theta3'", "Theta3' [rad/s]",
         {{8, 1.0, "Theta3'"}, {12, 1.0, "alpha'", true}}},
        {"theta4", "Diagrams 3.5 / 3.34: Theta4, dynamic and static", "Theta4 [urad]",
         {{5, urad, "dynamic"}, {22, urad, "static (3.61)", true}}},
        {"energy", "Diagram 3.6: vibrational energy TE' = T + V - I_A alpha'^2/2", "energy [J]",
         {{14, 1.0, "TE'"}}},
        {"gimbal_forces", "Figs. 3.26-3.28: rigid-body gimbal forces and torque",
         "force [N], torque [Nm]",
         {{15, 1.0, "F_x [N]"}, {16, 1.0, "F_y [N]"}, {17, 1.0, "M [Nm]", true}}},
        {"mast_moments", "Figs. 3.30-3.31: static moments at the mast springs", "moment [Nm]",
         {{18, 1.0, "M1 (base)"}, {19, 1.0, "M2 (joint)", true}}},
    };
  }
  if (kind == "response") {
    // Columns of ResponseCsv: 1 t, 2-5 th1, th2, th3 - alpha, th4, 6-9 rates,
    // 10 torque, 11 energy, 12 dish angle.
    return {
        {"theta1", "Theta1", "Theta1 [urad]", {{2, urad, "Theta1"}}},
        {"theta2", "Theta2", "Theta2 [urad]", {{3, urad, "Theta2"}}},
        {"theta3", "Theta3 - alpha", "Theta3' [urad]", {{4, urad, "Theta3 - alpha"}}},
        {"theta4", "Theta4", "Theta4 [urad]", {{5, urad, "Theta4"}}},
        {"energy", "total energy T + V", "energy [J]", {{11, 1.0, "T + V"}}},
        {"torque", "gimbal motor torque", "torque [Nm]", {{10, 1.0, "u"}}},
        {"dish_angle", "dish vibration Theta2 + (Theta3 - alpha) + Theta4", "angle [urad]",
         {{12, urad, "dish"}}},
    };
  }
  if (kind == "design") {
    // Columns of DesignCsv: 1 t, 2 dish (linear), 3 torque, 4 energy,
    // 5 dish (nonlinear, clipped), 6 torque, 7 energy.
    return {
        {"dish_angle", "closed-loop dish vibration, linear and nonlinear (clipped)", "angle [urad]",
         {{2, urad, "linear"}, {5, urad, "nonlinear, clipped", true}}},
        {"torque", "gimbal motor torque", "torque [Nm]",
         {{3, 1.0, "linear"}, {6, 1.0, "nonlinear, clipped", true}}},
        {"energy", "total energy T + V", "energy [J]",
         {{4, 1.0, "linear"}, {7, 1.0, "nonlinear, clipped", true}}},
    };
  }
  return {};
}

namespace {

std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

void RenderPlots(const std::string& directory, const std::string& csv_name,
                 const std::string& title_prefix, const std::vector<PlotSpec>& plots) {
  namespace fs = std::filesystem;
  const fs::path dir(directory);
  const fs::path staging = dir / (".plots-" + std::to_string(::getpid()));
  fs::create_directories(staging);
  std::ostringstream gp;
  gp << "set datafile separator ','\nset grid\nset key outside bottom center horizontal\n"
     << "set xlabel 'time [s]'\nset format y '%g'\nset autoscale xfix\n";
  const std::string data = Quote((dir / csv_name).string());
  for (const PlotSpec& p : plots) {
    std::ostringstream cmd;
    cmd << "plot ";
    for (size_t i = 0; i < p.series.size(); ++i) {
      const PlotSeries& s = p.series[i];
      cmd << (i ? ", " : "") << data << " every ::1 using 1:($" << s.column << "*" << s.scale
          << ") with lines lw 1.5 " << (s.dashed ? "dt 2 " : "") << "title " << Quote(s.label);
    }
    for (const char* ext : {"png", "svg"}) {
      gp << (std::string(ext) == "png" ? "set terminal pngcairo noenhanced size 1000,560 font 'sans,10'\n"
                                       : "set terminal svg noenhanced size 1000,560 font 'sans,10'\n");
      gp << "set output " << Quote((staging / (p.stem + "." + ext)).string()) << "\n";
      gp << "set title " << Quote(title_prefix + ": " + p.title) << "\n";
      gp << "set ylabel " << Quote(p.ylabel) << "\n" << cmd.str() << "\nunset output\n";
    }
  }
  const fs::path script = staging / "plots.gp";
  std::ofstream(script) << gp.str();
  const std::string command =
      "gnuplot " + Quote(script.string()) + " < /dev/null > " + Quote((staging / "gnuplot.log").string()) + " 2>&1";
  const int status = std::system(command.c_str());
  if (status != 0) {
    std::string log;
    std::ifstream in(staging / "gnuplot.log");
    std::getline(in, log);
    fs::remove_all(staging);
    throw std::runtime_error("gnuplot failed (" + std::to_string(status) + "): " + log);
  }
  for (const PlotSpec& p : plots) {
    for (const char* ext : {".png", ".svg"}) {
      fs::rename(staging / (p.stem + ext), dir / (p.stem + ext));
    }
  }
  fs::remove_all(staging);
}

}  // namespace antenna
