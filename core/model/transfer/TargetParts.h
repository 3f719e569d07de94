#pragma once
// What the rig transfer makes of the target's own parts before and after it carries the rig:
// the parts a known topology's landmarks file names by vertex range but its materials do not
// separate (ICT-FaceKit's mouth and eye sockets are in its face material), and the target's own
// eyeballs, which become the rig's eyes.

#include "model/rig/Face.h"

#include <string>
#include <utility>
#include <vector>

namespace mien::model
{

// A part given by the range of its vertices, first to last inclusive ("mouth_socket": [11248, 13293]).
using PartRange = std::pair<std::string, std::pair<int, int>>;

// Each range whose triangles (those with all three vertices in it) are some but not all of one
// part that is not an inner part becomes a part of its own, so that the warp does not fit the
// source's skin to the inside of the mouth and no tag reads the lips' weights onto it. Ranges that
// are whole parts, or cut across parts, or lie in an inner part (upper teeth within the teeth),
// change nothing. A mouth's part is coloured as a mouth's lining. Returns a note for each part made.
std::vector<std::string> carvePartRanges(Face& face, const std::vector<PartRange>& ranges);

// A closed loop of vertices along which a mesh's mouth or eye opens ("mouth": its inner lip).
using Opening = std::pair<std::string, std::vector<int>>;

// Each loop that is not yet open (a closed mouth, an eye covered by skin: MediaPipe's face) is cut
// open: the triangles with all three vertices on the loop, which span it, are taken out (the
// vertices stay, in their order, so posed copies and exports still match the file). A loop whose
// edges are already the mesh's boundary changes nothing. The parts' triangle numbers follow.
// Returns a note for each opening cut.
std::vector<std::string> cutOpenings(Face& face, const std::vector<Opening>& openings);

// Where the face has eyeballs of its own (parts named eyeball, sclera, iris, pupil or cornea),
// each side's pieces become that eye's mesh (out.leftEye, out.rightEye), its centre the centre of
// the sphere that fits the sclera (or the whole eyeball) best, the lid pivot moved with it, and the
// parts are hidden in the skin: the gaze primitives then turn the target's own eyes. A piece goes
// to the eye whose carried centre (out.rig's, from the warp) is nearer, within `reach` of it; a
// side with no piece keeps its carried eyeball. Returns the notes for the user.
std::vector<std::string> adoptEyeballParts(Face& out, float reach);

// The eyelids' tags reach one ring of vertices into the target's eye sockets (parts named for
// an eye and a socket: the lining behind the lids that ICT's head has), at half the weight of the
// lid vertex beside it, so that the socket's rim turns part of the way with the lid margin it
// hangs from rather than folding against it (ICT's Blink and Wink: 5 crossing pairs within its
// left socket). Returns how many vertices the tags gained.
int carryLidsIntoEyeSockets(Face& face);

// The centre and radius of the sphere nearest to the points in the least-squares sense of
// |x - c|² - r² (an algebraic fit: exact for points on a sphere); radius 0 for fewer than four
// points or points in one plane.
std::pair<Eigen::Vector3f, float> fitSphere(const std::vector<Eigen::Vector3f>& points);

} // namespace mien::model
