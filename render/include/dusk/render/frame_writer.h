// The frame writer: a rendered frame's files (the scene-linear EXR, then the display preview) on
// background threads, each written to a temp file and renamed, so that a frame on disk is always
// whole. At most two frames wait; the first write error is rethrown to the renderer.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "dusk/image.h"
#include "dusk/output/preview.h"
#include "dusk/render/renderer.h"
#include "dusk/render/settings.h"

namespace dusk::render {

class FrameWriter {
 public:
  // `common`: attributes every frame's EXR carries (version, config hash, GL renderer).
  // gpu_previews: the renderer makes the previews; otherwise the writer applies OpenColorIO.
  FrameWriter(const RenderSettings& settings, std::map<std::string, ImageAttribute> common, bool gpu_previews);
  ~FrameWriter();  // never throws; finish() reports errors
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;
  // Queues frame `frame` (waits while two are queued); rethrows an earlier write error.
  void push(int frame, RenderedFrame images);
  // Waits for every queued frame; rethrows the first write error.
  void finish();
  // Whether frame's outputs (EXR and preview) exist and read completely (--resume).
  static bool complete(const RenderSettings& settings, int frame);

 private:
  struct Job {
    int frame = 0;
    RenderedFrame images;
  };
  void stop();
  void run();
  void write(Job& job);
  const RenderSettings& settings_;
  std::map<std::string, ImageAttribute> common_;
  std::unique_ptr<output::Preview> preview_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Job> queue_;
  bool done_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> threads_;
};

}  // namespace dusk::render
