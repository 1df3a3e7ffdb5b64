// Off-screen rendering with OSMesa through Debian 12's VTK 9.1, which is built for X only
// (VTK_USE_X, no VTK_OPENGL_HAS_OSMESA). What makes it work without any X server:
//
//  1. We create an OSMesa core-profile 3.2 context ourselves and make it current.
//  2. VTK draws through vtkGenericOpenGLRenderWindow with SetOwnContext(false),
//     SetIsCurrent(true), SetReadyForRendering(true): it uses whatever context is current.
//  3. VTK loads GL entry points with GLEW, which asks glXGetProcAddressARB. We define that symbol
//     in the executable (exported with --export-dynamic-symbol, see render/vtk/CMakeLists.txt), so
//     it wins over libGLX's and hands out OSMesa's functions (OSMesaGetProcAddress). GL 1.1 entry
//     points are bound directly; libOSMesa is linked ahead of VTK so its symbols precede GLVND's.
//  4. glewInit() ends with its GLX part, which fails without a display; VTK then skips the rest of
//     its context set-up. Stand-ins for glXGetCurrentDisplay (handed out by the lookup above),
//     glXQueryVersion and glXGetClientString let it succeed. They return a dummy display that
//     nothing dereferences: no code in Orbita talks to X.
//
// Everything VTK/OSMesa-specific about the context is in this one file.
#include "osmesa_context.hpp"

#include <GL/osmesa.h>
#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>
#include <string>

#include "orbita/core/errors.hpp"

// ---- GLX stand-ins (C linkage, exported from the executable) ----------------------------------
namespace {
struct DummyDisplay {
  int unused = 0;
};
const DummyDisplay dummy_display;  // only its address is handed out; never read or written
void* dummy_display_address() {
  return const_cast<DummyDisplay*>(&dummy_display);
}

extern "C" void* orbita_glXGetCurrentDisplay() {
  return dummy_display_address();
}
}  // namespace

extern "C" {
using GlxProc = void (*)();
GlxProc glXGetProcAddressARB(const unsigned char* name) {
  const char* n = reinterpret_cast<const char*>(name);
  if (std::strcmp(n, "glXGetCurrentDisplay") == 0)
    return reinterpret_cast<GlxProc>(&orbita_glXGetCurrentDisplay);
  return reinterpret_cast<GlxProc>(OSMesaGetProcAddress(n));
}
GlxProc glXGetProcAddress(const unsigned char* name) {
  return glXGetProcAddressARB(name);
}
void* glXGetCurrentDisplay() {
  return dummy_display_address();
}
int glXQueryVersion(void*, int* major, int* minor) {
  if (major) *major = 1;
  if (minor) *minor = 4;
  return 1;
}
const char* glXGetClientString(void*, int) {
  return "";
}
}

// ---- The context -------------------------------------------------------------------------------
namespace orbita::render::detail {

// Exposes whether glewInit succeeded (VTK keeps it protected and only logs the failure).
class CheckedWindow : public vtkGenericOpenGLRenderWindow {
 public:
  static CheckedWindow* New();
  vtkTypeMacro(CheckedWindow,
               vtkGenericOpenGLRenderWindow)  // (the macro ends in a member definition: no ;)
      bool gl_ready() const {
    return this->GlewInitValid;
  }
};
vtkStandardNewMacro(CheckedWindow);

struct OffscreenContext::Impl {
  int width = 0, height = 0;
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> buffer;  // RGBA, OSMesa's colour buffer
  vtkSmartPointer<CheckedWindow> window;

  void make_current() {
    if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, width, height))
      throw RunError("render: OSMesaMakeCurrent failed");
  }
};

OffscreenContext::OffscreenContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw InputError("render: image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " out of range 1..16384");
  impl_->width = width;
  impl_->height = height;
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         2,
                         0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) throw RunError("render: cannot create an OSMesa OpenGL 3.2 core context");
  impl_->buffer.assign(std::size_t(4) * width * height, 0);
  impl_->make_current();

  auto& w = impl_->window;
  w = vtkSmartPointer<CheckedWindow>::New();
  w->SetOwnContext(false);
  w->SetSize(width, height);
  w->SetOffScreenRendering(1);
  w->SetIsCurrent(true);
  w->SetReadyForRendering(true);
  w->SetMultiSamples(0);
  // VTK asks the host to make the context current through this event.
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<Impl*>(client)->make_current();
  });
  cb->SetClientData(impl_.get());
  w->AddObserver(vtkCommand::WindowMakeCurrentEvent, cb);
  // glewInit (inside OpenGLInit) must come before Start(), which already calls GL functions.
  w->OpenGLInit();
  if (!w->gl_ready())
    throw RunError("render: VTK could not initialise OpenGL on the OSMesa context");
}

OffscreenContext::~OffscreenContext() {
  if (impl_->window) impl_->window->Finalize();
  impl_->window = nullptr;
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

vtkRenderWindow* OffscreenContext::window() {
  return impl_->window;
}
int OffscreenContext::width() const {
  return impl_->width;
}
int OffscreenContext::height() const {
  return impl_->height;
}

maps::RgbImage OffscreenContext::capture() {
  auto& w = impl_->window;
  impl_->make_current();
  w->Render();
  vtkNew<vtkUnsignedCharArray> px;
  // Reads VTK's own framebuffer (bottom row first) and flips to PNG order.
  w->GetPixelData(0, 0, impl_->width - 1, impl_->height - 1, /*front=*/0, px, /*right=*/0);
  maps::RgbImage img{impl_->width, impl_->height, {}};
  img.rgb.resize(std::size_t(3) * img.width * img.height);
  const std::size_t row = std::size_t(3) * img.width;
  for (int y = 0; y < img.height; ++y)
    std::memcpy(img.rgb.data() + row * y, px->GetPointer(0) + row * (img.height - 1 - y), row);
  return img;
}

}  // namespace orbita::render::detail
