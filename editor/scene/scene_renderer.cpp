#include "editor/scene/scene_renderer.h"

#include "engine/surface_mesh.h"

namespace donut {

SceneRenderer::SceneRenderer(const SceneRendererDesc& desc) : evaluate_({desc.shaderDir}), surface_({desc.shaderDir}) {
    surface_.setBumpMap(desc.bump);
}

bool SceneRenderer::evaluate(const ControlNet& net, int level) {
    const bool dispatched = evaluate_.evaluate(net, level);
    // The orientation only changes with the net; a coarse CPU evaluation.
    if (dispatched) orientation_ = netOrientation(net);
    return dispatched;
}

void SceneRenderer::draw(const OrbitCamera& camera, float aspect, const SceneStyle& style) {
    SurfaceDrawParams params;
    params.view = camera.view();
    params.projection = camera.projection(aspect);
    params.light = style.light;
    params.material = style.material;
    params.shading = style.shading;
    params.bump = style.bump && surface_.hasBumpMap();
    params.bumpStrength = style.bumpStrength;
    params.fill = style.fill;
    params.wireframe = style.wireframe;
    params.wireColour = wireColour(style.fill);
    params.orientation = orientation_;
    surface_.draw(evaluate_, params);
}

glm::vec3 wireColour(bool overFill) { return overFill ? glm::vec3(0.08f) : glm::vec3(0.85f, 0.7f, 0.3f); }

void clearFrame(const glm::vec3& background) {
    glClearColor(background.x, background.y, background.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

}  // namespace donut
