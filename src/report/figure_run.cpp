// One controller's figure, the analogue of the paper's Figs. 5-7: (a) desired and actual
// path, (b) a magnified part, (c) control signals, (d) tracking errors.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "figure_parts.hpp"
#include "format.hpp"

namespace snarc::report::detail {

namespace {

// Where the path is drawn: task plane (m) for planar arms, else joint 1 vs joint 2 (rad),
// else joint 1 vs time.
struct Space {
  ColumnView ax, ay, dx, dy;  ///< actual and desired
  std::string what, xlabel, ylabel;
  double zoom_scale = 1000.0;  ///< SI to the magnified panel's unit
  std::string zoom_unit;
  bool over_time = false;  ///< one joint: plotted against t
};

// Choose the path space from what was recorded.
Space space_of(const sim::Series& s) {
  Space sp;
  if (s.has_task) {
    sp = {{&s.p, 2, 0}, {&s.p, 2, 1}, {&s.p_d, 2, 0}, {&s.p_d, 2, 1}, "task path", "x (m)", "y (m)", 1000.0, "mm", false};
  } else if (s.joints >= 2) {
    sp = {{&s.q, s.joints, 0}, {&s.q, s.joints, 1}, {&s.q_d, s.joints, 0}, {&s.q_d, s.joints, 1},
          "joint path", "q_1 (rad)", "q_2 (rad)", 1000.0, "mrad", false};
  } else {
    sp = {{&s.t, 1, 0}, {&s.q, 1, 0}, {&s.t, 1, 0}, {&s.q_d, 1, 0}, "joint motion", "t (s)", "q_1 (rad)", 1000.0, "mrad", true};
  }
  return sp;
}

// Text of a number for a title.
std::string num(double v, int digits = 3) { return readable(v, digits); }

// Panel (a): the whole run, desired under actual, start marked.
void panel_path(FigureParts& f, const Space& sp, std::size_t n) {
  append_datablock(f.data, "pd", decimate_stride(sp.dx, sp.dy, 0, n, kMaxPoints));
  append_datablock(f.data, "pa", decimate_stride(sp.ax, sp.ay, 0, n, kMaxPoints));
  append_datablock(f.data, "p0", decimate_stride(sp.ax, sp.ay, 0, 1, 2));
  f.body += "set title " + gp_quote("(a) " + sp.what + ": desired and actual (whole run)") + "\n";
  f.body += "set xlabel " + gp_quote(sp.xlabel) + "\nset ylabel " + gp_quote(sp.ylabel) + "\n";
  f.body += sp.over_time ? "set size noratio\n" : "set size ratio -1\n";
  f.body += "set key outside right top vertical box\nset grid\n";
  f.body += "plot $pd using 1:2 with lines lw 4 lc rgb '#BBBBBB' title 'desired', "
            "$pa using 1:2 with lines lw 1.2 lc rgb '#0072B2' title 'actual', "
            "$p0 using 1:2 with points pt 7 ps 1.2 lc rgb '#D55E00' title 'start'\n";
}

// Panel (b): the final window, magnified around its largest gap between actual and desired.
void panel_zoom(FigureParts& f, const Space& sp, const sim::Series& s, double window) {
  const std::size_t n = s.t.size(), k0 = final_window_start(s.t, window);
  std::size_t worst = k0;
  double gap = -1.0;
  for (std::size_t k = k0; k < n; ++k) {
    const double g = sp.over_time ? std::fabs(sp.ay.at(k) - sp.dy.at(k))
                                  : std::hypot(sp.ax.at(k) - sp.dx.at(k), sp.ay.at(k) - sp.dy.at(k));
    if (std::isfinite(g) && g > gap) {
      gap = g;
      worst = k;
    }
  }
  const double span = s.t.back() - s.t[k0];
  const double sc = sp.zoom_scale;
  // A square window centred on the desired point, a few gaps wide (at least 2 units each way);
  // only the samples it shows are drawn.
  const double half = std::max(4.0 * std::max(gap, 0.0) * sc, 2.0);
  const double cx = sp.dx.at(worst) * sc, cy = sp.dy.at(worst) * sc;
  if (sp.over_time) {
    append_datablock(f.data, "zd", decimate_stride(sp.dx, sp.dy, k0, n, kMaxPoints));
    append_datablock(f.data, "za", decimate_stride(sp.ax, sp.ay, k0, n, kMaxPoints));
  } else {
    const Box box{(cx - half) / sc, (cx + half) / sc, (cy - half) / sc, (cy + half) / sc};
    append_datablock(f.data, "zd", decimate_in_box(sp.dx, sp.dy, k0, n, box, kMaxPoints));
    append_datablock(f.data, "za", decimate_in_box(sp.ax, sp.ay, k0, n, box, kMaxPoints));
  }
  Curve w;
  w.x = {sp.dx.at(worst), sp.ax.at(worst)};
  w.y = {sp.dy.at(worst), sp.ay.at(worst)};
  append_datablock(f.data, "zw", w);
  const std::string g_txt = gap >= 0 ? num(gap * sc) + " " + sp.zoom_unit : std::string("n/a");
  f.body += "set title " + gp_quote("(b) magnified: final " + num(span) + " s, largest gap " + g_txt + " at t = " +
                                    num(s.t[worst], 4) + " s") + "\n";
  if (sp.over_time) {
    f.body += "set xlabel 't (s)'\nset ylabel " + gp_quote("q_1 (" + sp.zoom_unit + ")") + "\nset size noratio\n";
    f.body += "plot $zd using 1:($2*" + shortest(sc) + ") with lines lw 4 lc rgb '#BBBBBB' title 'desired', "
              "$za using 1:($2*" + shortest(sc) + ") with lines lw 1.2 lc rgb '#0072B2' title 'actual'\n";
    return;
  }
  const std::string x = sp.xlabel.substr(0, sp.xlabel.find(' ')), y = sp.ylabel.substr(0, sp.ylabel.find(' '));
  f.body += "set xlabel " + gp_quote(x + " (" + sp.zoom_unit + ")") + "\nset ylabel " + gp_quote(y + " (" + sp.zoom_unit + ")") + "\n";
  f.body += "set size ratio -1\nset xrange [" + shortest(cx - half) + ":" + shortest(cx + half) + "]\n";
  f.body += "set yrange [" + shortest(cy - half) + ":" + shortest(cy + half) + "]\n";
  const std::string u = "using ($1*" + shortest(sc) + "):($2*" + shortest(sc) + ")";
  f.body += "plot $zd " + u + " with lines lw 4 lc rgb '#BBBBBB' title 'desired', $za " + u +
            " with lines lw 1.2 lc rgb '#0072B2' title 'actual', $zw " + u +
            " with linespoints pt 7 ps 0.8 lc rgb '#D55E00' title 'largest gap'\n";
  f.body += "set autoscale xy\n";
}

// Panel (c): commanded u_j(t) with the +-limit of each joint.
void panel_u(FigureParts& f, const sim::Scenario& sc, const sim::Series& s) {
  const std::string unit = u_unit(sc);
  const std::size_t n = s.t.size();
  f.body += "set title '(c) control signals u_j (commanded)'\nset xlabel 't (s)'\nset ylabel " +
            gp_quote("u (" + unit + ")") + "\nset size noratio\nset key inside top center horizontal opaque box\n";
  std::string plot = "plot ";
  double lo = std::numeric_limits<double>::quiet_NaN(), hi = lo;
  for (std::size_t j = 0; j < s.joints; ++j) {
    // append(), not "u" + s: GCC 12 gives a false -Wrestrict warning for the latter.
    const std::string name = std::string("u").append(std::to_string(j + 1));
    const Curve c = decimate_envelope({&s.t, 1, 0}, {&s.u_cmd, s.joints, j}, 0, n, kMaxPoints);
    append_datablock(f.data, name, c);
    y_extent(c, lo, hi);
    plot += std::string(j > 0 ? ", " : "") + "$" + name + " using 1:2 with lines lw 1 lc rgb '" + joint_color(j) +
            "' dt " + line_dash(j) + " title 'u_" + std::to_string(j + 1) + "'";
  }
  // One grey pair of limit lines when every joint has the same limit, else one per joint.
  bool same = true;
  for (std::size_t j = 1; j < s.joints; ++j) same = same && u_limit(sc, j) == u_limit(sc, 0);
  for (std::size_t j = 0; j < (same ? std::min<std::size_t>(1, s.joints) : s.joints); ++j) {
    const double lim = u_limit(sc, j);
    if (!std::isfinite(lim) || lim >= 1e8) continue;
    const std::string l = shortest(lim), color = same ? "#555555" : joint_color(j);
    const std::string label = same ? "±u_max = " : "±u_max," + std::to_string(j + 1) + " = ";
    y_extent(Curve{{0.0, 0.0}, {-lim, lim}}, lo, hi);
    plot += ", " + l + " with lines dt 2 lw 1.5 lc rgb '" + color + "' title '" + label + num(lim) + " " + unit + "', -" + l +
            " with lines dt 2 lw 1.5 lc rgb '" + color + "' notitle";
  }
  f.body += yrange_with_key_room(lo, hi) + plot + "\nset autoscale y\n";
}

// Panel (d): e_j(t) in mrad.
void panel_e(FigureParts& f, const sim::Series& s) {
  const std::size_t n = s.t.size();
  f.body += "set title '(d) tracking errors e_j = q_j - q_d,j'\nset xlabel 't (s)'\nset ylabel 'e (mrad)'\n"
            "set key inside top right opaque box\n";
  std::string plot = "plot ";
  for (std::size_t j = 0; j < s.joints; ++j) {
    const std::string name = std::string("e").append(std::to_string(j + 1));
    append_datablock(f.data, name, decimate_envelope({&s.t, 1, 0}, {&s.e, s.joints, j}, 0, n, kMaxPoints));
    plot += std::string(j > 0 ? ", " : "") + "$" + name + " using 1:($2*1000) with lines lw 1 lc rgb '" + joint_color(j) +
            "' dt " + line_dash(j) + " title 'e_" + std::to_string(j + 1) + "'";
  }
  f.body += plot + "\n";
}

// Panel (a) for arms without a planar task space and more than two joints: every q_j(t),
// desired (thick, light) under actual.
void panel_joints(FigureParts& f, const sim::Series& s) {
  const std::size_t n = s.t.size();
  f.body += "set title '(a) joint motion q_j(t): desired (thick, light) and actual'\nset xlabel 't (s)'\n"
            "set ylabel 'q (rad)'\nset size noratio\nset key outside right top vertical box\nset grid\n";
  std::string plot = "plot ";
  for (std::size_t j = 0; j < s.joints; ++j) {
    const std::string d = std::string("qd").append(std::to_string(j + 1)), a = std::string("qa").append(std::to_string(j + 1));
    append_datablock(f.data, d, decimate_stride({&s.t, 1, 0}, {&s.q_d, s.joints, j}, 0, n, kMaxPoints));
    append_datablock(f.data, a, decimate_stride({&s.t, 1, 0}, {&s.q, s.joints, j}, 0, n, kMaxPoints));
    plot += std::string(j > 0 ? ", " : "") + "$" + d + " using 1:2 with lines lw 4 lc rgb '#40" +
            std::string(joint_color(j) + 1) + "' notitle, $" + a + " using 1:2 with lines lw 1 lc rgb '" + joint_color(j) +
            "' dt " + line_dash(j) + " title 'q_" + std::to_string(j + 1) + "'";
  }
  f.body += plot + "\n";
}

// Panel (b) likewise: e_j over the final window, magnified (mrad).
void panel_joints_zoom(FigureParts& f, const sim::Series& s, double window) {
  const std::size_t n = s.t.size(), k0 = final_window_start(s.t, window);
  f.body += "set title " + gp_quote("(b) magnified: e_j over the final " + num(s.t.back() - s.t[k0]) + " s") +
            "\nset xlabel 't (s)'\nset ylabel 'e (mrad)'\nset size noratio\nset key outside right top vertical box\n";
  std::string plot = "plot ";
  for (std::size_t j = 0; j < s.joints; ++j) {
    const std::string name = std::string("ze").append(std::to_string(j + 1));
    append_datablock(f.data, name, decimate_envelope({&s.t, 1, 0}, {&s.e, s.joints, j}, k0, n, kMaxPoints));
    plot += std::string(j > 0 ? ", " : "") + "$" + name + " using 1:($2*1000) with lines lw 1 lc rgb '" + joint_color(j) +
            "' dt " + line_dash(j) + " title 'e_" + std::to_string(j + 1) + "'";
  }
  f.body += plot + "\n";
}

}  // namespace

// The 2 x 2 multiplot.
FigureParts run_figure(const sim::Scenario& sc, const sim::RunResult& r) {
  FigureParts f;
  const sim::Series& s = r.series;
  const Space sp = space_of(s);
  std::string title = r.controller + " (" + r.type + ")  -  scenario " + sc.name;
  if (!r.completed) title += "  -  stopped at t = " + num(r.t_end, 4) + " s: " + r.error;
  f.body = "reset\nset multiplot layout 2,2 title " + gp_quote(title) + " font ',13'\n";
  // A path in a plane only for a planar task space or two joints; otherwise joint-space panels.
  if (s.has_task || s.joints <= 2) {
    panel_path(f, sp, s.t.size());
    panel_zoom(f, sp, s, sc.final_window);
  } else {
    panel_joints(f, s);
    panel_joints_zoom(f, s, sc.final_window);
  }
  panel_u(f, sc, s);
  panel_e(f, s);
  f.body += "unset multiplot\n";
  return f;
}

}  // namespace snarc::report::detail
