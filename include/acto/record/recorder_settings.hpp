#pragma once
// RecorderSettings: what a Recorder writes, where and how often (docs/recording.md).
#include <filesystem>
#include <string>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/graph/order_parameters.hpp"
#include "acto/graph/proximity_graph.hpp"

namespace acto {

struct RecorderSettings {
  std::filesystem::path out = "run";   ///< the run's directory
  double frame_interval = 1.0;         ///< frames/NNNNNN.csv and links.csv rows every this many seconds
  double record_interval = 1.0;        ///< an order_parameters.csv row every this many seconds
  bool vtk = false;                    ///< vtk/NNNNNN.vtk beside every frame (3D scenes)
  std::vector<double> graphml_at;      ///< graphs/t_<time>.graphml at these times (s)
  double cutoff = default_proximity_cutoff;  ///< the proximity graph's d_cut (µm)
  bool output_thread = true;           ///< write beside the steps, on a second thread
  bool overwrite = false;              ///< replace an earlier run's output in `out`
  bool restart = false;                ///< continue the run in `out` from the scene's clock
  std::filesystem::path checkpoint;    ///< the checkpoint written at the end (empty: none)
  double checkpoint_interval = 0;      ///< also every this many seconds (0: at the end only)
  /// How the order_parameters.csv rows are computed, on the output thread: its threads, exact or
  /// sampled betweenness (sampled adds the columns betweenness_epsilon and betweenness_delta).
  OrderParameterSettings analysis{};

  void validate() const {
    if (out.empty()) throw error("out: expected a directory, got an empty path");
    require_positive("frame_interval (s)", frame_interval);
    require_positive("record_interval (s)", record_interval);
    require_positive("cutoff (µm)", cutoff);
    require_non_negative("checkpoint_interval (s)", checkpoint_interval);
    if (checkpoint_interval > 0 && checkpoint.empty())
      throw error("checkpoint_interval = " + detail::to_text(checkpoint_interval) + " s needs a checkpoint path");
    for (double t : graphml_at) require_non_negative("graphml_at time (s)", t);
    analysis.validate("analysis.");
    if (overwrite && restart) throw error("overwrite and restart: expected at most one (a restart keeps its run's output)");
  }
};

}  // namespace acto
