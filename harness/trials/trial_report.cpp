// Reporting trials (trial_report.hpp).
#include "weft/harness/trials/trial_report.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "trial_json.hpp"
#include "weft/harness/common/progress.hpp"
#include "weft/harness/report/gnuplot.hpp"

namespace weft::harness {
namespace {

// Seed 002 §VII-B, Table III (32 of each type) and the stage rates the paper gives.
std::optional<Tally> paper_type(const std::string& type) {
  if (type == "shorts") return Tally{30, 32};
  if (type == "tshirt") return Tally{21, 32};
  if (type == "towel") return Tally{25, 32};
  return std::nullopt;
}

std::string paper_stage(const std::string& stage) {
  if (stage == "pick_up") return "95 % of 80 (§VII-B)";
  if (stage == "recognition") return "98 % (Table I, ARF)";
  if (stage == "spreading") return "83 % of T-shirts (§VII-B)";
  return "-";
}

std::string paper_rate(const std::optional<Tally>& t) {
  if (!t) return "- (not folded in the paper)";
  char text[48];
  std::snprintf(text, sizeof text, "%d/%d %.0f %%", t->successes, t->trials, 100.0 * t->successes / t->trials);
  return text;
}

}  // namespace

std::string trials_table(const TrialSummary& s) {
  std::ostringstream out;
  char line[512];  // the closing lines run to about 300 characters
  out << s.options.task << ": " << s.options.trials << " episodes, seed " << s.options.seed << ", fault rate "
      << s.options.fault_rate << ", " << format_duration(s.wall_s) << " wall\n\n";
  std::snprintf(line, sizeof line, "%-10s %-36s %s\n", "garment", "weft: folded  rate  wilson95", "seed 002 Table III");
  out << line;
  for (const auto& [type, t] : s.by_type) {
    std::snprintf(line, sizeof line, "%-10s %-36s %s\n", type.c_str(), rate_text(t).c_str(),
                  paper_rate(paper_type(type)).c_str());
    out << line;
  }
  std::snprintf(line, sizeof line, "%-10s %-36s %s\n\n", "total", rate_text(s.total).c_str(), "76/96 79 %");
  out << line;
  std::snprintf(line, sizeof line, "%-12s %-36s %s\n", "stage", "passed/reached  rate  wilson95", "paper");
  out << line;
  for (const char* stage : {"pick_up", "recognition", "unfolding", "spreading", "folding"}) {
    const auto t = s.stages.find(stage);
    if (t == s.stages.end()) continue;
    std::snprintf(line, sizeof line, "%-12s %-36s %s\n", stage, rate_text(t->second).c_str(),
                  paper_stage(stage).c_str());
    out << line;
  }
  out << failures_text(s);
  std::snprintf(line, sizeof line,
                "\ndisagreements: engine said folded, truth did not: %d; truth saw folded, engine did not: %d\n"
                "robot time: %.0f s a garment on average (paper: 480 s); perception: %.3f %% of it (target ≤ 1 %%)\n"
                "wall time: %.1f s an episode on one core on average (target ≤ 20 s)\n",
                s.engine_only, s.truth_only, s.robot_s_mean, 100 * s.perception_share, s.episode_wall_s_mean);
  out << line;
  return out.str();
}

std::string trials_json(const TrialSummary& s) {
  nlohmann::json by_type = nlohmann::json::object();
  for (const auto& [type, t] : s.by_type) {
    nlohmann::json entry = tally_json(t);
    const auto ci = wilson95(t.successes, t.trials);
    entry["wilson95"] = {ci[0], ci[1]};
    entry["stages"] = stages_json(s.stages_by_type.at(type));
    by_type[type] = entry;
  }
  nlohmann::json episodes = nlohmann::json::array();
  for (const FoldEpisodeResult& e : s.episodes) {
    nlohmann::json grasps = nlohmann::json::array();
    for (const hw_emul::GraspTruth& g : e.grasps)
      grasps.push_back({{"robot_s", g.robot_s},
                        {"arm", g.arm},
                        {"landmark", g.nearest.landmark},
                        {"distance_m", g.nearest.distance_m}});
    episodes.push_back({{"type", hw_emul::to_string(e.spec.type)},
                        {"seed", e.spec.seed},
                        {"garments", e.garments},
                        {"success", e.verdict.success()},
                        {"engine_folded", e.verdict.engine_folded},
                        {"truth_folded", e.verdict.truth_folded},
                        {"verdict", e.verdict.summary()},
                        {"stages", verdicts_json(e.verdict.stages)},
                        {"truth",
                         {{"garment_on_area", e.truth.garment_on_area},
                          {"folded", e.truth.folded},
                          {"reason", e.truth.reason},
                          {"corner_spread_m", e.truth.corner_spread_m},
                          {"footprint_share", e.truth.footprint_share},
                          {"height_m", e.truth.height_m},
                          {"garments_lifted", e.truth.garments_lifted}}},
                        {"robot_s", e.robot_s},
                        {"perception_s", e.perception_s},
                        {"wall_s", e.wall_s},
                        {"events", events_json(e.events)},
                        {"truth_grasps", grasps}});
  }
  nlohmann::json json = run_json(s, s.options);
  json.update(nlohmann::json{{"by_type", by_type}, {"episodes", episodes}});
  return json.dump(2) + "\n";
}

void write_trials_chart(const TrialSummary& s, const std::string& png_path) {
  std::ostringstream data;
  data << "# index weft_percent lo_percent hi_percent paper_percent type\n";
  int index = 0;
  const auto row = [&](const std::string& name, const Tally& t, double paper) {
    const auto ci = wilson95(t.successes, t.trials);
    data << index++ << " " << (t.trials ? 100.0 * t.successes / t.trials : 0.0) << " " << 100 * ci[0] << " "
         << 100 * ci[1] << " " << paper << " \"" << name << "\"\n";
  };
  for (const auto& [type, t] : s.by_type) {
    const auto p = paper_type(type);
    row(type, t, p ? 100.0 * p->successes / p->trials : -1);
  }
  row("total", s.total, 100.0 * 76 / 96);
  const std::string script = "set title '" + s.options.task + ": folded per garment type (seed " +
                             std::to_string(s.options.seed) +
                             ", bars: Wilson 95 %), beside seed 002 Table III'\n"
                             "set ylabel 'episodes folded (%)'\nset yrange [0:105]\nset grid ytics\nset key top left\n"
                             "set style fill solid 0.7 border -1\nset boxwidth 0.35\nset xrange [-0.6:" +
                             std::to_string(index - 0.4) +
                             "]\n"
                             "plot $DATA using ($1-0.18):2:xtic(6) with boxes lc rgb '#1f77b4' title 'weft', "
                             "'' using ($1-0.18):2:3:4 with yerrorbars lc 'black' pt 0 notitle, "
                             "'' using ($1+0.18):($5 < 0 ? 1/0 : $5) with boxes lc rgb '#999999' title 'seed 002'\n";
  draw_chart({png_path, data.str(), script, 900, 600});
}

}  // namespace weft::harness
