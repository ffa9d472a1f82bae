#include "NodeAnimation.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "GameObject.h"
#include "Transform.h"
#include "core/Log.h"

namespace td {

namespace {

glm::dvec4 normalizedOr(const glm::dvec4& q, const glm::dvec4& fallback) {
  const double len = glm::length(q);
  return len > 0.0 && std::isfinite(len) ? q / len : fallback;
}

constexpr glm::dvec4 kIdentity{0.0, 0.0, 0.0, 1.0};

// Cubic Hermite (glTF 2.0, Appendix C): v_k, v_(k+1) the values, b_k the out-tangent of key k,
// a_(k+1) the in-tangent of key k+1, both scaled by the interval td; u in [0, 1].
glm::dvec4 hermite(const glm::dvec4& v0, const glm::dvec4& b0, const glm::dvec4& v1, const glm::dvec4& a1,
                   double td, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2.0 * u3 - 3.0 * u2 + 1.0) * v0 + td * (u3 - 2.0 * u2 + u) * b0 + (-2.0 * u3 + 3.0 * u2) * v1 +
         td * (u3 - u2) * a1;
}

}  // namespace

bool AnimationTrack::valid() const {
  if (times.empty()) return false;
  if (interpolation == AnimationInterpolation::CubicSpline)
    return times.size() >= 2 && values.size() == 3 * times.size();
  return values.size() == times.size();
}

double AnimationClip::duration() const {
  double last = 0.0;
  for (const AnimationTrack& t : tracks)
    if (!t.times.empty()) last = std::max(last, double(t.times.back()));
  return last;
}

glm::vec4 slerpRotation(const glm::vec4& a, const glm::vec4& b, double t) {
  const glm::dvec4 qa = normalizedOr(glm::dvec4(a), kIdentity);
  glm::dvec4 qb = normalizedOr(glm::dvec4(b), kIdentity);
  if (glm::dot(qa, qb) < 0.0) qb = -qb;  // q and -q are one rotation: take the shorter arc
  // The angle between them as 4-vectors, by atan2: exact near 0, where acos(dot) is not.
  const double angle = 2.0 * std::atan2(glm::length(qa - qb), glm::length(qa + qb));
  const double s = std::sin(angle);
  const glm::dvec4 q = s < 1e-12 ? qa + (qb - qa) * t
                                 : qa * (std::sin((1.0 - t) * angle) / s) + qb * (std::sin(t * angle) / s);
  return glm::vec4(normalizedOr(q, qa));
}

glm::vec4 sampleTrack(const AnimationTrack& track, double time) {
  const bool cubic = track.interpolation == AnimationInterpolation::CubicSpline;
  const bool rotation = track.property == AnimatedProperty::Rotation;
  const auto value = [&](size_t k) { return cubic ? track.values[3 * k + 1] : track.values[k]; };
  const auto finish = [&](const glm::dvec4& v) {
    return rotation ? glm::vec4(normalizedOr(v, kIdentity)) : glm::vec4(v);
  };
  const std::vector<float>& times = track.times;
  if (!(time > times.front())) return finish(value(0));  // NaN holds the first key too
  if (time >= times.back()) return finish(value(times.size() - 1));
  // The key at or before `time`: times[k] <= time < times[k + 1].
  const size_t k = size_t(std::upper_bound(times.begin(), times.end(), time,
                                           [](double t, float key) { return t < double(key); }) -
                          times.begin()) - 1;
  const double t0 = times[k], t1 = times[k + 1], td = t1 - t0;
  const double u = (time - t0) / td;
  switch (track.interpolation) {
    case AnimationInterpolation::Step: return finish(value(k));
    case AnimationInterpolation::Linear:
      if (rotation) return slerpRotation(value(k), value(k + 1), u);
      return glm::vec4(glm::dvec4(value(k)) + (glm::dvec4(value(k + 1)) - glm::dvec4(value(k))) * u);
    case AnimationInterpolation::CubicSpline:
      return finish(hermite(glm::dvec4(track.values[3 * k + 1]), glm::dvec4(track.values[3 * k + 2]),
                            glm::dvec4(track.values[3 * k + 4]), glm::dvec4(track.values[3 * k + 3]), td, u));
  }
  return finish(value(k));
}

NodeAnimation::NodeAnimation(GameObject& owner, std::shared_ptr<const AnimationClip> clip,
                             std::vector<Transform*> targets)
    : Script(owner), clip_(clip ? std::move(clip) : std::make_shared<const AnimationClip>()) {
  for (size_t i = 0; i < clip_->tracks.size(); ++i) {
    const AnimationTrack& t = clip_->tracks[i];
    if (!t.valid() || t.target >= targets.size() || !targets[t.target]) {
      log::warning() << owner.name() << ": animation '" << clip_->name << "' track " << i
                     << (t.valid() ? " names no target" : " has times and values that do not agree")
                     << "; it is not played";
      continue;
    }
    tracks_.push_back({&t, targets[t.target]});
    duration_ = std::max(duration_, double(t.times.back()));
  }
}

void NodeAnimation::setTime(double seconds) {
  if (!std::isfinite(seconds) || !(duration_ > 0.0)) {
    time_ = 0.0;
  } else if (looping_) {
    time_ = std::fmod(seconds, duration_);
    if (time_ < 0.0) time_ += duration_;
  } else {
    time_ = std::clamp(seconds, 0.0, duration_);
  }
}

void NodeAnimation::advance(double seconds) {
  if (!playing_ || !std::isfinite(seconds)) return;
  setTime(time_ + seconds * speed_);
  applyPose();
}

void NodeAnimation::seek(double seconds) {
  setTime(seconds);
  applyPose();
}

void NodeAnimation::setSpeed(double speed) {
  if (std::isfinite(speed)) speed_ = speed;
}

void NodeAnimation::applyPose() const {
  for (const Played& p : tracks_) {
    const glm::vec4 v = sampleTrack(*p.track, time_);
    switch (p.track->property) {
      case AnimatedProperty::Position: p.target->setPosition(glm::vec3(v)); break;
      case AnimatedProperty::Rotation: p.target->setRotation(glm::quat(v.w, v.x, v.y, v.z)); break;
      case AnimatedProperty::Scale: p.target->setScale(glm::vec3(v)); break;
    }
  }
}

}  // namespace td
