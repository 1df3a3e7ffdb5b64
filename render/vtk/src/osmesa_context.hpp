#pragma once
// An off-screen OpenGL context (OSMesa, software) with a VTK render window drawing into it. Never
// needs an X server: see osmesa_context.cpp for how VTK's X-only build is made to accept it.
#include <cstdint>
#include <memory>
#include <vector>

#include "orbita/maps/rgb_image.hpp"

class vtkRenderWindow;

namespace orbita::render::detail {

class OffscreenContext {
 public:
  // Creates an OSMesa core-profile 3.2 context of width x height pixels and makes it current on
  // the calling thread. Throws RunError when OSMesa or VTK's OpenGL set-up fails.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // The VTK window bound to this context: add renderers to it, then call capture().
  vtkRenderWindow* window();
  // Renders the window and returns its pixels.
  maps::RgbImage capture();
  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orbita::render::detail
