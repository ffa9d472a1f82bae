#pragma once
// Keyframe animation of objects' position, rotation and scale, played as a Script: the
// clip (shared, so many players may play one), and per track the Transform it moves.
//
// Time-based, as FPSController is: each frame the clock advances by the frame's delta time
// times the speed, and the pose is the clip evaluated at that clock, in closed form. So the
// pose at a given elapsed time is the same at 10, 60 or 240 fps (no per-frame integration),
// and a long frame simply lands further on.
//
// Interpolation follows glTF 2.0 (3.11 and Appendix C):
//   STEP         the previous key's value, until the next key's time;
//   LINEAR       lerp for positions and scales, slerp for rotations (the shorter way round);
//   CUBICSPLINE  the cubic Hermite spline through the keys, with each key's in- and out-tangent
//                scaled by the interval (t_(k+1) - t_k); rotations normalized after.
// Before a track's first key and after its last, its end keys hold (clamped).
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "Script.h"

namespace td {

class Transform;

enum class AnimationInterpolation { Step, Linear, CubicSpline };
enum class AnimatedProperty { Position, Rotation, Scale };

struct AnimationTrack {
  size_t target = 0;  // into the player's targets
  AnimatedProperty property = AnimatedProperty::Position;
  AnimationInterpolation interpolation = AnimationInterpolation::Linear;
  std::vector<float> times;  // seconds, strictly increasing
  // One value per key; CUBICSPLINE three per key: in-tangent, value, out-tangent (glTF's
  // order). Positions and scales in xyz; rotations as quaternions (x, y, z, w).
  std::vector<glm::vec4> values;
  // Times and values agree (counts, at least one key, at least two for CUBICSPLINE).
  bool valid() const;
};

struct AnimationClip {
  std::string name;
  std::vector<AnimationTrack> tracks;
  double duration() const;  // the last key time of any track; 0 for none
};

// The track's value at `time` seconds, clamped to its end keys; a rotation is a unit
// quaternion (x, y, z, w). Requires track.valid().
glm::vec4 sampleTrack(const AnimationTrack& track, double time);

// glTF's slerp (Appendix C): unit quaternions as (x, y, z, w), the shorter arc, computed in
// double precision; the result normalized.
glm::vec4 slerpRotation(const glm::vec4& a, const glm::vec4& b, double t);

class NodeAnimation final : public Script {
 public:
  // `targets[track.target]` is what each track moves; they must outlive the player (objects of
  // the same scene do). A track that is not valid() or names no target is dropped with a
  // warning. Starts playing, looping, at time 0.
  NodeAnimation(GameObject& owner, std::shared_ptr<const AnimationClip> clip, std::vector<Transform*> targets);

  void update() override { advance(deltaTime()); }

  // While playing: time += seconds * speed, wrapped (looping) or clamped into [0, duration],
  // then the pose is set. Paused: nothing changes (a paused player leaves its targets alone).
  void advance(double seconds);
  void play() { playing_ = true; }
  void pause() { playing_ = false; }
  bool playing() const { return playing_; }
  // Jumps to `seconds` (wrapped or clamped as advance does) and sets the pose, paused or not.
  void seek(double seconds);
  void setSpeed(double speed);  // a multiplier of elapsed time; negative plays backwards; non-finite ignored
  double speed() const { return speed_; }
  void setLooping(bool on) { looping_ = on; }
  bool looping() const { return looping_; }

  double time() const { return time_; }
  double duration() const { return duration_; }
  const AnimationClip& clip() const { return *clip_; }
  size_t trackCount() const { return tracks_.size(); }  // the tracks played

  void applyPose() const;  // sets every target to the clip at time()

 private:
  void setTime(double seconds);
  std::shared_ptr<const AnimationClip> clip_;
  struct Played {
    const AnimationTrack* track;
    Transform* target;
  };
  std::vector<Played> tracks_;
  double duration_ = 0.0;
  double time_ = 0.0;
  double speed_ = 1.0;
  bool playing_ = true;
  bool looping_ = true;
};

}  // namespace td
