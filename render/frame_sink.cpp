// FrameSink: bounded snapshot queue, render thread, sticky colour ranges and camera.
#include "render/frame_sink.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "core/background_thread.h"
#include "render/frame_renderer.h"

namespace csph::render {

namespace {

std::string frame_name(const std::string& field, long index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "_%05ld.png", index);
  return field + buf;
}

// A user region in the meridian plane, made symmetric about the axis when mirrored.
Region mirrored_region(const Region& r) {
  const double m = std::max(std::abs(r[0]), std::abs(r[1]));
  return {-m, m, r[2], r[3]};
}

// What a warm-up draws (FrameRenderer::warm_up): four particles of an axisymmetric body, one of
// them failed (the open-circle shader), with a scalar field.
Snapshot warm_up_snapshot() {
  Snapshot s;
  s.geometry = Geometry::axisymmetric;
  s.body_names = {"warm_up"};
  s.x = {0.5e-3, 1.5e-3, 0.5e-3, 1.5e-3};
  s.y = {0.5e-3, 0.5e-3, 1.5e-3, 1.5e-3};
  s.spacing.assign(4, 1e-3);
  s.body.assign(4, 0);
  s.fields = {SnapshotField{"pressure", "Pa", 1, {}, {-1e8, 0.0, 1e8, 2e8}},
              SnapshotField{"failed", "", 1, {}, {0.0, 0.0, 0.0, 1.0}}};
  return s;
}

}  // namespace

FrameSink::FrameSink(const RenderRequest& request, const std::string& out_dir, std::size_t queue_depth)
    : request_(request),
      png_dir_((std::filesystem::path(out_dir) / "png").string()),
      depth_(std::max<std::size_t>(1, queue_depth)) {
  if (!request_.enabled) return;
  if (request_.width < 16 || request_.height < 16 || request_.width > 8192 || request_.height > 8192)
    throw std::runtime_error("render size " + std::to_string(request_.width) + "x" +
                             std::to_string(request_.height) + " is outside 16..8192 pixels");
  for (const auto& [field, r] : request_.ranges)
    if (!(r.second > r.first))
      throw std::runtime_error("render range for '" + field + "' must have min < max");
  if (request_.region) {
    const auto& g = *request_.region;
    if (!(g[1] > g[0] && g[3] > g[2]))
      throw std::runtime_error("render region must be {xmin, xmax, ymin, ymax} with min < max");
  }
  std::error_code ec;
  std::filesystem::create_directories(png_dir_, ec);
  if (ec) throw std::runtime_error("cannot create " + png_dir_ + ": " + ec.message());
  // llvmpipe rasterises on threads of its own, one a core, unless told otherwise: beside a
  // solver that keeps every core busy they only compete with it (and with each other), for
  // about 5 % more CPU than drawing on the render thread itself. Read when Mesa creates its
  // first context, on the render thread; set here, before that thread starts. A value the
  // user gave is kept.
  setenv("LP_NUM_THREADS", "0", 0);
  worker_ = std::thread(&FrameSink::run, this);
}

FrameSink::~FrameSink() { finish(); }

void FrameSink::submit(Snapshot s) {
  long index;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    index = next_index_;
  }
  submit(std::move(s), index);
}

void FrameSink::submit(Snapshot s, long frame_index) {
  submit(std::make_shared<const Snapshot>(std::move(s)), frame_index);
}

void FrameSink::submit(SharedSnapshot s, long frame_index) {
  if (!worker_.joinable()) return;
  std::unique_lock<std::mutex> lock(mutex_);
  next_index_ = frame_index + 1;
  if (broken_ || closing_) return;
  not_full_.wait(lock, [&] { return queue_.size() < depth_ || broken_; });
  if (broken_) return;
  queue_.emplace_back(frame_index, std::move(s));
  pending_.fetch_add(1, std::memory_order_relaxed);
  lock.unlock();  // woken, the renderer need not wait for the solver's thread to let go
  not_empty_.notify_one();
}

void FrameSink::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  not_empty_.notify_all();
  if (worker_.joinable()) worker_.join();
}

long FrameSink::frames_written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

std::optional<Range> FrameSink::range_for(const std::string& field) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = ranges_.find(field);
  if (it == ranges_.end()) return std::nullopt;
  return it->second;
}

void FrameSink::warn(const std::string& message) const {
  std::cerr << "csph render: warning: " << message << '\n';
}

void FrameSink::run() {
  run_in_background();
  std::unique_ptr<FrameRenderer> renderer;
  auto make_renderer = [&] {
    renderer = std::make_unique<FrameRenderer>(request_.width, request_.height);
    renderer->set_png_level(1);  // a run's frames (with Z_RLE every zlib level encodes alike: png_encode.h)
  };
  // The first frame's fixed cost (the context's framebuffers, VTK's shaders, the first touch of
  // their memory: about 0.25 s at 1280x720) paid now, while the solver sets up and leaves a
  // core idle, rather than at the run's first frame, when the solver gives up a thread for it.
  // Best effort: if it fails, the first frame makes the renderer again and reports the error.
  try {
    make_renderer();
    const Snapshot s = warm_up_snapshot();
    FrameSpec spec;
    spec.field = "pressure";
    spec.range = {-1e8, 2e8};
    spec.mirror_axis = request_.mirror_axis;
    spec.revolved = request_.revolved;
    spec.view = frame_region(s, request_.mirror_axis);
    renderer->warm_up(s, spec);
  } catch (const std::exception&) {
    renderer.reset();
  }
  for (;;) {
    std::pair<long, SharedSnapshot> item;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      not_empty_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;
      item = std::move(queue_.front());
      queue_.pop_front();
    }
    not_full_.notify_one();
    try {
      if (!renderer) make_renderer();
      render_one(*renderer, *item.second, item.first);
      pending_.fetch_sub(1, std::memory_order_relaxed);
    } catch (const std::exception& e) {
      warn(std::string(e.what()) + "; no further frames are rendered");
      std::lock_guard<std::mutex> lock(mutex_);
      broken_ = true;
      queue_.clear();
      pending_.store(0, std::memory_order_relaxed);
      not_full_.notify_all();
      return;
    }
  }
}

void FrameSink::render_one(FrameRenderer& renderer, const Snapshot& s, long index) {
  FrameSpec spec;
  spec.mirror_axis = request_.mirror_axis;
  spec.view = view_for(s);
  spec.revolved = request_.revolved;
  for (const std::string& field : request_.fields) {
    std::optional<ScalarField> f;
    try {
      f = select_field(s, field);
    } catch (const std::invalid_argument& e) {
      if (warned_missing_.insert(field).second) warn(std::string(e.what()) + "; not rendered");
      continue;
    }
    if (!f) {
      if (warned_missing_.insert(field).second)
        warn("field '" + field + "' is not in the snapshots; not rendered");
      continue;
    }
    spec.field = field;
    spec.range = range_of(field, *f);
    const std::string stem = request_.revolved ? field + "_revolved" : field;
    renderer.render(s, spec, (std::filesystem::path(png_dir_) / frame_name(stem, index)).string());
    std::lock_guard<std::mutex> lock(mutex_);
    ++written_;
  }
}

Range FrameSink::range_of(const std::string& field, const ScalarField& f) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (const auto it = ranges_.find(field); it != ranges_.end()) return it->second;
  }
  std::optional<Range> fixed;
  if (const auto it = request_.ranges.find(field); it != request_.ranges.end())
    fixed = it->second;
  else if (f.is_flag)
    fixed = Range{0.0, 1.0};
  Range r = fixed ? *fixed : value_range(f.values).value_or(Range{0.0, 0.0});
  if (!fixed) {
    if (is_degenerate(r)) return r;  // not fixed yet: the next frame with a spread decides
    r = widen(r, 0.05);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ranges_[field] = r;
  return r;
}

Region FrameSink::view_for(const Snapshot& s) {
  const bool mirror = request_.mirror_axis && s.geometry == Geometry::axisymmetric;
  if (request_.region) return mirror ? mirrored_region(*request_.region) : *request_.region;
  const Region bounds = particle_bounds(s, mirror);
  if (!view_)
    view_ = with_margin(bounds, 0.08);
  else if (!contains(*view_, bounds))
    view_ = region_union(*view_, with_margin(bounds, 0.08));
  return *view_;
}

}  // namespace csph::render
