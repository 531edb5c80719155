#pragma once
// Recorder: the output of a run, for any scene, as acto_paper_scene writes it (docs/recording.md):
// frames, links, order parameters, VTK, GraphML and checkpoints, written on a second thread beside
// the steps; a restart keeps the rows up to its checkpoint's time, and a new run never mixes with
// an earlier one's output. Use:
//
//   Recorder record({.out = "run", .checkpoint = "run/final.ckpt"});
//   record.start(scene, integrator);                 // after a restart's load_checkpoint
//   for (...) { integrator.step(scene); record.after_step(scene, integrator); }
//   record.finish(scene, integrator);                // the last frame, the checkpoint
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/core/schedule.hpp"
#include "acto/graph/binding_graph.hpp"
#include "acto/graph/gelation.hpp"
#include "acto/graph/order_parameter_record.hpp"
#include "acto/graph/order_parameters.hpp"
#include "acto/graph/polymer.hpp"
#include "acto/graph/proximity_graph.hpp"
#include "acto/io/atomic_file.hpp"
#include "acto/io/background_job.hpp"
#include "acto/io/checkpoint.hpp"
#include "acto/io/graphml.hpp"
#include "acto/io/vtk.hpp"
#include "acto/record/capture.hpp"
#include "acto/record/csv_rows.hpp"
#include "acto/record/frame_csv.hpp"
#include "acto/record/recorder_settings.hpp"
#include "acto/record/run_directory.hpp"

namespace acto {

template <int Dim>
class Recorder {
 public:
  explicit Recorder(RecorderSettings settings) : s_(std::move(settings)), output_(s_.output_thread) {
    s_.validate();
    if (s_.vtk && Dim != 3) throw error("vtk: VTK frames are written for 3D scenes only");
  }
  // Its output jobs hold `this`: a recorder stays where it was made.
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;
  const RecorderSettings& settings() const { return s_; }

  /// Prepares the directory (an error here, before any step, for a path that cannot be written or
  /// that holds another run) and, for a new run, writes the scene's state at its start.
  template <class Scene, class Integrator>
  void start(const Scene& scene, const Integrator& integrator) {
    static_assert(Scene::dimension == Dim);
    const double dt = integrator.parameters().dt;
    if (!s_.checkpoint.empty()) record::require_writable_file(s_.checkpoint, "checkpoint");
    record::prepare_run_directory(s_.out, s_.overwrite, s_.restart);
    std::filesystem::create_directories(s_.out / "frames");
    if (s_.vtk) std::filesystem::create_directories(s_.out / "vtk");
    if (!s_.graphml_at.empty()) std::filesystem::create_directories(s_.out / "graphs");
    frames_ = Schedule(s_.frame_interval, dt);
    records_ = Schedule(s_.record_interval, dt);
    checkpoints_ = s_.checkpoint_interval > 0 ? Schedule(s_.checkpoint_interval, dt) : Schedule();
    graphml_steps_.clear();
    for (double t : s_.graphml_at) graphml_steps_.push_back(steps_in(t, dt));
    records_text_ = kept_rows("order_parameters.csv", scene.time(), "");
    require_same_betweenness(records_text_);
    const std::string links = kept_rows("links.csv", scene.time(), std::string(record::links_header));
    io::write_atomically(s_.out / "links.csv", [&](std::ostream& out) { out << links; });
    last_frame_step_ = scene.step_count();
    if (!s_.restart) write_output(scene, true, true);
  }

  /// Writes what is due after the step just taken.
  template <class Scene, class Integrator>
  void after_step(const Scene& scene, const Integrator& integrator) {
    const std::uint64_t step = scene.step_count();
    const bool frame = frames_.due(step);
    write_output(scene, frame, records_.due(step) || graphml_due(step));
    if (frame) last_frame_step_ = step;
    if (checkpoints_.due(step)) {
      output_.run([path = s_.checkpoint, bytes = checkpoint_bytes(scene, integrator)] { write_checkpoint(path, bytes); });
    }
  }

  /// The last frame (if the last step was not one), the output's end, then the checkpoint.
  template <class Scene, class Integrator>
  void finish(const Scene& scene, const Integrator& integrator) {
    if (scene.step_count() != last_frame_step_) write_output(scene, true, false);
    last_frame_step_ = scene.step_count();
    output_.wait();
    if (!s_.checkpoint.empty()) save_checkpoint(scene, integrator, s_.checkpoint);
  }

 private:
  // A restart keeps the rows of `name` up to its time; a new run starts the table afresh.
  std::string kept_rows(const char* name, double time, const std::string& fresh) const {
    if (!s_.restart || !std::filesystem::exists(s_.out / name)) return fresh;
    std::ifstream in(s_.out / name, std::ios::binary);
    return record::rows_until(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), time);
  }
  // A restart appends rows under its run's header: sampled betweenness's columns must be in it
  // exactly when they are in the rows.
  void require_same_betweenness(const std::string& kept) const {
    if (kept.empty()) return;
    const bool header_sampled = kept.substr(0, kept.find('\n')).find(",betweenness_epsilon,") != std::string::npos;
    const bool sampled = s_.analysis.betweenness == BetweennessMethod::sampled;
    if (header_sampled != sampled)
      throw error("analysis.betweenness = " + std::string(sampled ? "sampled" : "exact") + ": the run in " + s_.out.string() +
                  " recorded " + (header_sampled ? "sampled" : "exact") + " betweenness (order_parameters.csv); a restart keeps it");
  }
  bool graphml_due(std::uint64_t step) const {
    for (std::uint64_t s : graphml_steps_)
      if (s == step) return true;
    return false;
  }
  static void write_checkpoint(const std::filesystem::path& path, const std::string& bytes) {
    io::write_atomically(path, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); },
                         std::ios::out | std::ios::trunc | std::ios::binary);
  }

  template <class Scene>
  void write_output(const Scene& scene, bool frame, bool record) {
    if (!frame && !record) return;
    auto c = record::capture(scene, frame, record, frame && s_.vtk);
    c.frame = static_cast<std::size_t>(std::llround(scene.time() / s_.frame_interval));
    if (record)
      for (std::size_t i = 0; i < graphml_steps_.size(); ++i)
        if (graphml_steps_[i] == scene.step_count()) {
          char name[48];
          std::snprintf(name, sizeof name, "t_%.3f.graphml", s_.graphml_at[i]);
          c.graphml_names.emplace_back(name);
        }
    // The jobs run one after another, so records_text_ and the files are touched by one at a time.
    output_.run([this, c = std::move(c)] {
      if (c.frame_due) write_frame_files(c);
      if (c.record_due) write_order_parameters(c);
    });
  }
  void write_frame_files(const record::Capture<Dim>& c) const {
    record::write_frame_csv(s_.out / "frames" / record::numbered(c.frame, "csv"), c.snapshot);
    std::string links;
    for (const auto& [kind, pairs] : c.links) record::append_links(links, c.time, pairs, kind);
    io::append_atomically(s_.out / "links.csv", links);
    if constexpr (Dim == 3)
      if (s_.vtk) io::write_vtk(s_.out / "vtk" / record::numbered(c.frame, "vtk"), c.snapshot, c.centres);
  }
  void write_order_parameters(const record::Capture<Dim>& c) {
    const auto graph = proximity_graph(c.snapshot, s_.cutoff);
    const auto p = order_parameters(graph, s_.analysis);
    const auto gel = gelation(binding_graph(c.snapshot.filaments(), merge_pairs(c.links)));
    if constexpr (Dim == 3) {
      const auto polymer = polymer_shape(c.snapshot);
      record::append_order_parameters(records_text_, c.time, order_parameter_record(p, &polymer, &gel));
    } else {
      record::append_order_parameters(records_text_, c.time, order_parameter_record(p, nullptr, &gel));
    }
    io::write_atomically(s_.out / "order_parameters.csv", [&](std::ostream& out) { out << records_text_; });
    for (const auto& name : c.graphml_names) io::write_graphml(s_.out / "graphs" / name, graph, io::graphml_attributes(graph, p));
  }

  RecorderSettings s_;
  io::BackgroundJob output_;
  Schedule frames_, records_, checkpoints_;
  std::vector<std::uint64_t> graphml_steps_;
  std::uint64_t last_frame_step_ = 0;
  std::string records_text_;
};

}  // namespace acto
