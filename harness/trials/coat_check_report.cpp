// Reporting coat-check trials (coat_check_report.hpp).
#include "weft/harness/trials/coat_check_report.hpp"

#include <cstdio>
#include <sstream>

#include "trial_json.hpp"
#include "weft/harness/common/progress.hpp"

namespace weft::harness {
namespace {

// Seed 004 §V-B.4, Table I: of 12 runs, picked 11, the boundary perceived in 10 of those, regrasped in 8.
struct PaperRow {
  const char* stage;
  const char* label;
  const char* paper;
};
constexpr PaperRow table_one[] = {{"picked", "picked", "11/12  91.7 %"},
                                  {"boundary_perceived", "boundary perceived", "10/11  90.9 %"},
                                  {"boundary_regrasp", "boundary regrasp", " 8/10  80.0 %"}};

nlohmann::json episode_json(const CoatCheckEpisodeResult& e) {
  return {{"seed", e.spec.seed},
          {"success", e.success()},
          {"engine_rim_held", e.engine_rim_held},
          {"truth_rim_held", e.truth_rim_held},
          {"verdict", e.summary()},
          {"boundary_found", e.boundary_found},
          {"stages", verdicts_json(e.stages)},
          {"truth",
           {{"picked", e.truth.picked},
            {"boundary_perceived", e.truth.boundary.perceived},
            {"boundary_mean_m", e.truth.boundary.mean_m},
            {"boundary_max_m", e.truth.boundary.max_m},
            {"boundary_rim_covered", e.truth.boundary.rim_covered},
            {"rim_held", e.truth.rim.held},
            {"rim_particles_held", e.truth.rim.rim_particles},
            {"rim_arc_share", e.truth.rim.arc_share},
            {"rim_arc_m", e.truth.rim.arc_m}}},
          {"robot_s", e.robot_s},
          {"perception_s", e.perception_s},
          {"wall_s", e.wall_s},
          {"events", events_json(e.events)}};
}

}  // namespace

std::string coat_check_table(const CoatCheckSummary& s) {
  std::ostringstream out;
  char line[512];
  out << s.options.task << ": " << s.options.trials << " episodes, seed " << s.options.seed << ", fault rate "
      << s.options.fault_rate << ", " << format_duration(s.wall_s) << " wall\n\n";
  std::snprintf(line, sizeof line, "%-20s %-36s %s\n", "seed 004 Table I", "weft: passed/reached  rate  wilson95",
                "paper");
  out << line;
  for (const PaperRow& row : table_one) {
    const auto t = s.stages.find(row.stage);
    std::snprintf(line, sizeof line, "%-20s %-36s %s\n", row.label,
                  rate_text(t == s.stages.end() ? Tally{} : t->second).c_str(), row.paper);
    out << line;
  }
  std::snprintf(line, sizeof line, "%-20s %-36s %s\n", "whole §V-B sequence", rate_text(s.total).c_str(),
                " 8/12  66.7 %");
  out << line;
  out << "§V-C hang on the hat stand: not carried out (the paper gives no figure)\n";
  const DetectionQuality& q = s.detection;
  std::snprintf(line, sizeof line,
                "\ndetection on the held caps: a polygon for %d of %d; on the rim for %d of them, off it (false "
                "positives) %d;\n  corners to the rim: median %.1f mm, 90th percentile %.1f mm; the polygons on the "
                "rim trace a median %.0f %% of it\n",
                q.found, q.held_caps, q.on_rim, q.found - q.on_rim, 1000 * q.median_mean_m, 1000 * q.p90_mean_m,
                100 * q.median_rim_covered);
  out << line;
  out << failures_text(s);
  std::snprintf(line, sizeof line,
                "\ndisagreements: engine said rim held, truth did not: %d; truth saw it held, engine did not: %d\n"
                "robot time: %.0f s an episode on average (the paper gives none); perception: %.3f %% of it\n"
                "wall time: %.1f s an episode on one core on average\n",
                s.engine_only, s.truth_only, s.robot_s_mean, 100 * s.perception_share, s.episode_wall_s_mean);
  out << line;
  return out.str();
}

std::string coat_check_json(const CoatCheckSummary& s) {
  nlohmann::json episodes = nlohmann::json::array();
  for (const CoatCheckEpisodeResult& e : s.episodes) episodes.push_back(episode_json(e));
  nlohmann::json json = run_json(s, s.options);
  json.update(nlohmann::json{{"detection",
                              {{"held_caps", s.detection.held_caps},
                               {"found", s.detection.found},
                               {"on_rim", s.detection.on_rim},
                               {"false_positives", s.detection.found - s.detection.on_rim},
                               {"median_mean_m", s.detection.median_mean_m},
                               {"p90_mean_m", s.detection.p90_mean_m},
                               {"median_rim_covered", s.detection.median_rim_covered}}},
                             {"episodes", episodes}});
  return json.dump(2) + "\n";
}

}  // namespace weft::harness
