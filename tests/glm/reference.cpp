// Prints what the real GLM computes for the cases the slides teach, one "name v1 v2 ..." line
// each, so wvp-core's tests can compare with the library itself (Debian: libglm-dev).
// Matrices are printed row by row (GLM stores columns: m[col][row]).
#include <cstdio>
#define GLM_FORCE_RADIANS
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/ext/matrix_clip_space.hpp>

using dquat = glm::dquat;
using dvec3 = glm::dvec3;
using dmat4 = glm::dmat4;

static void q(const char* name, const dquat& v) {
    // The slides' order: scalar first (a = w), then i, j, k (x, y, z).
    std::printf("%s %.17g %.17g %.17g %.17g\n", name, v.w, v.x, v.y, v.z);
}
static void m(const char* name, const dmat4& v) {
    std::printf("%s", name);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) std::printf(" %.17g", v[c][r]);
    std::printf("\n");
}

int main() {
    const double yaw = glm::radians(120.0), pitch = glm::radians(45.0), roll = glm::radians(30.0);
    // The constructor the slides call "pitch, yaw, roll order".
    dquat qe = dquat(dvec3(pitch, yaw, roll));
    q("quat_vec3", qe);
    // The course order, built as the slide advises.
    dquat qc = dquat(dvec3(0, yaw, 0)) * dquat(dvec3(pitch, 0, 0)) * dquat(dvec3(0, 0, roll));
    q("quat_course", qc);
    m("mat4_course", glm::mat4_cast(qc));
    // The slide's three ways of building the same 45° rotation about y.
    q("qe45", dquat(dvec3(0, glm::radians(45.0), 0)));
    q("qv45", dquat(std::cos(glm::radians(22.5)), 0, std::sin(glm::radians(22.5)), 0));
    dquat qa = glm::rotate(dquat(1, 0, 0, 0), glm::radians(45.0), dvec3(0, 1, 0));
    q("qa45", qa);
    dquat qb = dquat(dvec3(glm::radians(30.0), 0, 0));
    q("qp", qb * qa);
    q("qnn", glm::normalize(dquat(-1, 0, 2, 3)));
    q("rotate_local", glm::rotate(qc, glm::radians(6.0), dvec3(0, 1, 0)));
    q("inverse", glm::inverse(dquat(1, 2, 3, 4)));
    q("conjugate", glm::conjugate(dquat(1, 2, 3, 4)));
    std::printf("dot %.17g\n", glm::dot(dquat(1, 2, 3, 4), dquat(5, 6, 7, 8)));
    std::printf("length %.17g\n", glm::length(dquat(1, 2, 3, 4)));
    m("perspective_no", glm::perspectiveRH_NO(glm::radians(90.0), 1.25, 0.5, 9.5));
    m("perspective_zo", glm::perspectiveRH_ZO(glm::radians(90.0), 1.25, 0.5, 9.5));
    m("ortho_no", glm::orthoRH_NO(-2.5, 2.5, -2.0, 2.0, 0.5, 9.5));
    m("ortho_zo", glm::orthoRH_ZO(-2.5, 2.5, -2.0, 2.0, 0.5, 9.5));
    m("look_at", glm::lookAtRH(dvec3(0, 3, 0), dvec3(3, -1, -5), dvec3(0, 1, 0)));
    // The starship's world matrix, T·Ry·Rx·Rz·S, built with GLM's own transform functions.
    dmat4 w = glm::translate(dmat4(1), dvec3(3, -1, -5));
    w = glm::rotate(w, glm::radians(120.0), dvec3(0, 1, 0));
    w = glm::rotate(w, glm::radians(45.0), dvec3(1, 0, 0));
    m("world", w);
    // rotate re-normalizes the axis only when |length - 1| > 0.001; angleAxis never does.
    // A unit direction (0.48, 0.6, 0.64) scaled to each length; 0 gives GLM's 0 * (1/0) = NaN.
    const double lengths[] = {1.0005, 0.9995, 1.002, 0.0};
    const char* names[] = {"1.0005", "0.9995", "1.002", "0"};
    for (int i = 0; i < 4; ++i) {
        const dvec3 axis = lengths[i] * dvec3(0.48, 0.6, 0.64);
        char name[64];
        std::snprintf(name, sizeof name, "rotate_len_%s", names[i]);
        q(name, glm::rotate(qc, glm::radians(50.0), axis));
        std::snprintf(name, sizeof name, "angle_axis_len_%s", names[i]);
        q(name, glm::angleAxis(glm::radians(50.0), axis));
    }
    // extractEulerAngleYXZ near the lock, from GLM's own Ry(yaw)·Rx(pitch)·Rz(roll): the
    // matrix's rows, then yaw, pitch, roll.
    const double pitches[] = {89.999, 89.9999999, -89.9999999};
    const char* pitch_names[] = {"89.999", "89.9999999", "-89.9999999"};
    for (int i = 0; i < 3; ++i) {
        const dmat4 e = glm::eulerAngleYXZ(glm::radians(37.0), glm::radians(pitches[i]), glm::radians(-23.0));
        char name[64];
        std::snprintf(name, sizeof name, "euler_yxz_%s", pitch_names[i]);
        m(name, e);
        double t1, t2, t3;
        glm::extractEulerAngleYXZ(e, t1, t2, t3);
        std::printf("extract_yxz_%s %.17g %.17g %.17g\n", pitch_names[i], t1, t2, t3);
    }
    return 0;
}
