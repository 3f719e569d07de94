#pragma once
// ARKit's 52 blend shapes as Apple spells them (ARFaceAnchor.BlendShapeLocation), in Live Link
// Face's column order (eyes left then right, JawForward, JawRight, JawLeft, MouthRight before
// MouthLeft). Live Link writes them in PascalCase ("EyeBlinkLeft"): the same names, matched
// without case.

#include <array>
#include <string>

namespace mien::plugin
{

inline constexpr std::array<const char*, 52> arkitNames{"eyeBlinkLeft",
                                                        "eyeLookDownLeft",
                                                        "eyeLookInLeft",
                                                        "eyeLookOutLeft",
                                                        "eyeLookUpLeft",
                                                        "eyeSquintLeft",
                                                        "eyeWideLeft",
                                                        "eyeBlinkRight",
                                                        "eyeLookDownRight",
                                                        "eyeLookInRight",
                                                        "eyeLookOutRight",
                                                        "eyeLookUpRight",
                                                        "eyeSquintRight",
                                                        "eyeWideRight",
                                                        "jawForward",
                                                        "jawRight",
                                                        "jawLeft",
                                                        "jawOpen",
                                                        "mouthClose",
                                                        "mouthFunnel",
                                                        "mouthPucker",
                                                        "mouthRight",
                                                        "mouthLeft",
                                                        "mouthSmileLeft",
                                                        "mouthSmileRight",
                                                        "mouthFrownLeft",
                                                        "mouthFrownRight",
                                                        "mouthDimpleLeft",
                                                        "mouthDimpleRight",
                                                        "mouthStretchLeft",
                                                        "mouthStretchRight",
                                                        "mouthRollLower",
                                                        "mouthRollUpper",
                                                        "mouthShrugLower",
                                                        "mouthShrugUpper",
                                                        "mouthPressLeft",
                                                        "mouthPressRight",
                                                        "mouthLowerDownLeft",
                                                        "mouthLowerDownRight",
                                                        "mouthUpperUpLeft",
                                                        "mouthUpperUpRight",
                                                        "browDownLeft",
                                                        "browDownRight",
                                                        "browInnerUp",
                                                        "browOuterUpLeft",
                                                        "browOuterUpRight",
                                                        "cheekPuff",
                                                        "cheekSquintLeft",
                                                        "cheekSquintRight",
                                                        "noseSneerLeft",
                                                        "noseSneerRight",
                                                        "tongueOut"};

// The PascalCase column name Live Link Face writes: "eyeBlinkLeft" -> "EyeBlinkLeft".
inline std::string pascalCase(const char* name)
{
  std::string text(name);
  text[0] = static_cast<char>(text[0] - 'a' + 'A');
  return text;
}

} // namespace mien::plugin
