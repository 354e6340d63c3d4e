// The report of `weft trials`: a table that follows seed 002's Table III (our successes per garment type
// beside the paper's), the stages and failures; the JSON contract; a chart of the rates.
#pragma once

#include <string>

#include "weft/harness/trials/trial_run.hpp"

namespace weft::harness {

std::string trials_table(const TrialSummary& summary);

// The keys: task, seed, trials, successes, wilson95 [lo, hi], stages {name: {successes, trials}}, by_type
// {type: {successes, trials, wilson95, stages}}, failures {stage: {reason: count}}, disagreements
// {engine_only, truth_only}, robot_s_mean, perception_share, and episodes (each one's type, seed and verdict).
std::string trials_json(const TrialSummary& summary);

// Per garment type: our rate with its Wilson interval and the paper's rate (gnuplot; weft::Error when gnuplot
// is missing).
void write_trials_chart(const TrialSummary& summary, const std::string& png_path);

}  // namespace weft::harness
