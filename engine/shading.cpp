#include "shading.h"

#include "robust_normal.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace donut {

glm::vec3 phong(const Light& light, const Material& material, glm::vec3 normal, glm::vec3 toEye) {
    const glm::vec3 L = light.direction;
    const float NdotL = glm::dot(normal, L);
    const glm::vec3 R = glm::reflect(-L, normal);
    const float RdotV = std::max(glm::dot(R, toEye), 0.0f);
    const float specular = NdotL > 0.0f ? std::pow(RdotV, material.shininess) : 0.0f;
    return light.ambient * material.ambient + light.diffuse * material.diffuse * std::max(NdotL, 0.0f) +
           light.specular * material.specular * specular;
}

glm::vec3 bumpedNormal(glm::vec3 N, glm::vec3 normal, glm::vec3 tangentU, glm::vec3 tangentV, float dTdu, float dTdv) {
    if (dTdu == 0.0f && dTdv == 0.0f) return normal;  // flat: exactly the unbumped normal
    const glm::vec3 perturbed = N + dTdu * crossDirection(N, tangentV) - dTdv * crossDirection(N, tangentU);
    const glm::vec3 bumped = unitOrZero(perturbed);
    return bumped == glm::vec3(0.0f) ? normal : bumped;
}

glm::vec3 bumpedNormal(glm::vec3 tangentU, glm::vec3 tangentV, float dTdu, float dTdv, glm::vec3 fallback) {
    const glm::vec3 N = glm::cross(tangentU, tangentV);
    return bumpedNormal(N, robustNormal(tangentU, tangentV, fallback), tangentU, tangentV, dTdu, dTdv);
}

}  // namespace donut
