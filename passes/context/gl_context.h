#pragma once
// An OpenGL 4.3 core context, headless (EGL) or in a window (GLFW), behind one
// interface. Creation either yields a current context with the GL functions
// loaded and compute shaders available, or throws donut::Error saying what
// was found instead.
#include "engine/log.h"

#include <memory>
#include <string>

namespace donut {

struct GlInfo {
    int major = 0;
    int minor = 0;
    std::string version;
    std::string renderer;
    std::string vendor;
    std::string platform;  // "EGL surfaceless", "EGL device", "GLFW"
};

struct ContextDesc {
    bool debug = false;  // KHR_debug messages and GL errors go to the logger
    // Window contexts only:
    int width = 1280;
    int height = 720;
    std::string title = "donut";
    bool visible = true;
    bool vsync = true;
    // Of the window's own framebuffer; 1 = none. The editor multisamples in
    // an offscreen target of its own when DrawTuning asks for it.
    int samples = 1;
};

class GlContext {
public:
    virtual ~GlContext() = default;
    virtual void makeCurrent() = 0;
    const GlInfo& info() const { return info_; }
    // Counts GL errors and high-severity debug messages seen since creation
    // (only when created with debug = true).
    int debugErrorCount() const;

    struct DebugState;  // shared with the KHR_debug callback

protected:
    GlInfo info_;
    // Loads glad, checks the version, installs the debug callback.
    void finishSetUp(void* (*getProc)(const char*), const ContextDesc& desc, const Logger& log);

private:
    std::shared_ptr<DebugState> debug_;
};

// Headless: EGL surfaceless (Mesa), else the EGL device platform (NVIDIA).
std::unique_ptr<GlContext> createHeadlessContext(const ContextDesc& desc, const Logger& log);

// Checks a context's version string and extensions for OpenGL 4.3 with
// compute shaders; empty when fine, else the message naming what was found.
std::string checkGlRequirements(int major, int minor, const std::string& version, const std::string& renderer);

}  // namespace donut
