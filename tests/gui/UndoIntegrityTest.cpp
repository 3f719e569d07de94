// Undo integrity: long random sequences of gestures of every kind (pose, muscles, tags, library,
// keys, renames; drags and sweeps merged), interleaved as a user moves between the docks. Each
// gesture must be exactly one undo step, and undoing (then redoing) one step at a time must give
// back exactly the state recorded after each step: undo-all/redo-all alone cannot see two
// gestures wrongly merged into one step.

#include "gui/MergeId.h"
#include "gui/Session.h"
#include "model/document/RigEdits.h"
#include "model/generator/DefaultFace.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace
{

using mien::gui::DocumentParts;
using mien::gui::Session;

struct Snapshot
{
  mien::model::Document document;
  mien::model::Expression pose;
  bool operator==(const Snapshot&) const = default;
};

Snapshot snapshot(const Session& s)
{
  return {s.document(), s.pose()};
}

constexpr int editKinds = 7;
// The kinds whose docks merge a gesture's edits (drags, sweeps, strokes) into one step.
bool merges(int kind)
{
  return kind == 0 || kind == 1 || kind == 3 || kind == 5;
}

// One random edit of the given kind, through the same session calls the docks use.
void randomEdit(Session& session, std::mt19937& rng, int kind, int mergeId)
{
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  const mien::model::PrimitiveSet primitives = session.primitives();
  switch (kind)
  {
    case 0: // a primitive
    {
      const mien::model::PrimitiveInfo& info = primitives[pick(primitives.size())];
      session.setPrimitive(info.name, info.usualMin + unit(rng) * (info.usualMax - info.usualMin), mergeId);
      break;
    }
    case 1: // move a muscle (symmetric, as the editor does)
    {
      mien::model::Rig rig = session.face().rig;
      const int m = pick(static_cast<int>(rig.muscles.size()));
      rig.muscles[static_cast<size_t>(m)].head += Eigen::Vector3f(unit(rng) - 0.5f, unit(rng) - 0.5f, 0) * 0.01f;
      rig.muscles[static_cast<size_t>(m)].zoneDegrees = 20 + 40 * unit(rng);
      mien::model::followPartner(rig, m);
      session.setRig(std::move(rig), "Move muscle", mergeId);
      break;
    }
    case 2: // add or delete a muscle
    {
      mien::model::Rig rig = session.face().rig;
      if (rig.muscles.size() > 10 && unit(rng) < 0.5f)
      {
        rig.muscles.erase(rig.muscles.begin() + pick(static_cast<int>(rig.muscles.size())));
      }
      else
      {
        mien::model::LinearMuscle m = rig.muscles.front();
        m.name = "Extra_" + std::to_string(rng());
        m.mirror.clear();
        rig.muscles.push_back(m);
      }
      session.setRig(std::move(rig), "Add or delete muscle");
      break;
    }
    case 3: // paint a tag
    {
      mien::model::TagSet tags = session.face().tags;
      std::vector<int> vertices;
      std::vector<float> strength;
      const int start = pick(session.face().mesh.vertexCount() - 50);
      for (int v = start; v < start + 30; ++v)
      {
        vertices.push_back(v);
        strength.push_back(unit(rng));
      }
      mien::model::paintTag(tags, unit(rng) < 0.5f ? "jaw" : "cheek", vertices, strength, unit(rng) < 0.3f);
      session.setTags(std::move(tags), "Paint", mergeId);
      break;
    }
    case 4: // the library
    {
      mien::model::ExpressionLibrary library = session.document().library;
      if (library.size() > 3 && unit(rng) < 0.4f)
      {
        library.remove(library.expressions()[static_cast<size_t>(pick(library.size()))].name);
      }
      else if (library.size() > 0 && unit(rng) < 0.5f)
      {
        library.rename(library.expressions()[static_cast<size_t>(pick(library.size()))].name,
                       "Renamed " + std::to_string(rng()));
      }
      else
      {
        library.add(mien::model::fromValues("New " + std::to_string(rng()), session.poseValues(), primitives));
      }
      session.setLibrary(std::move(library), "Library");
      break;
    }
    case 5: // keys
    {
      if (session.document().clips.empty())
      {
        session.setClips({mien::model::Clip{"Clip", 30.0, {}}}, "New clip");
        break;
      }
      mien::model::Clip clip = session.document().clips.front();
      mien::model::Curve& curve = clip.curves[primitives[pick(primitives.size())].name];
      if (!curve.empty() && unit(rng) < 0.3f)
      {
        curve.removeKey(static_cast<size_t>(pick(static_cast<int>(curve.size()))));
      }
      else if (!curve.empty() && unit(rng) < 0.5f)
      {
        curve.moveKey(static_cast<size_t>(pick(static_cast<int>(curve.size()))), pick(60) / 30.0, unit(rng));
      }
      else
      {
        curve.insertKey(mien::model::Key{pick(60) / 30.0, unit(rng)});
      }
      session.setClip(0, std::move(clip), "Keys", mergeId);
      break;
    }
    default: // a rename across rig, library, clips and pose in one edit
    {
      mien::model::Rig rig = session.face().rig;
      const int m = pick(static_cast<int>(rig.muscles.size()));
      const std::string from = rig.muscles[static_cast<size_t>(m)].name;
      const std::string to = "Renamed_" + std::to_string(rng());
      DocumentParts parts;
      parts.library = session.document().library;
      parts.clips = session.document().clips;
      parts.pose = session.pose();
      mien::model::renameReferences(from, to, *parts.library, *parts.clips, *parts.pose);
      rig.muscles[static_cast<size_t>(m)].name = to;
      for (mien::model::LinearMuscle& other : rig.muscles)
      {
        if (other.mirror == from)
        {
          other.mirror = to;
        }
      }
      parts.rig = std::move(rig);
      session.edit("Rename", std::move(parts));
    }
  }
}

class UndoIntegrity : public ::testing::TestWithParam<unsigned>
{
};

TEST_P(UndoIntegrity, EachGestureIsOneStepAndEachUndoStepGivesBackTheStateBeforeIt)
{
  Session session;
  session.replaceDocument(mien::model::defaultDocument(), {});
  std::mt19937 rng(GetParam());
  // afterStep[k]: the document when the undo stack holds k steps.
  std::vector<Snapshot> afterStep{snapshot(session)};
  int edits = 0;
  for (int gesture = 0; gesture < 80; ++gesture)
  {
    const int kind = static_cast<int>(rng() % editKinds);
    // A drag or sweep: several edits under one fresh id; otherwise one edit.
    const bool drag = merges(kind) && rng() % 3 != 0;
    const int mergeId = drag ? mien::gui::newMergeId() : 0;
    const int steps = drag ? 2 + static_cast<int>(rng() % 5) : 1;
    const int before = session.undoStack()->count();
    for (int i = 0; i < steps; ++i, ++edits)
    {
      randomEdit(session, rng, kind, mergeId);
    }
    ASSERT_EQ(session.undoStack()->count(), before + 1)
      << "gesture " << gesture << " (kind " << kind << ", " << steps << " edits) is one undo step";
    afterStep.push_back(snapshot(session));
  }
  ASSERT_GT(edits, session.undoStack()->count()) << "some gestures merged several edits";
  for (int k = session.undoStack()->count() - 1; k >= 0; --k)
  {
    session.undoStack()->undo();
    ASSERT_TRUE(snapshot(session) == afterStep[static_cast<size_t>(k)]) << "undo down to step " << k;
  }
  EXPECT_FALSE(session.isModified());
  for (size_t k = 1; k < afterStep.size(); ++k)
  {
    session.undoStack()->redo();
    ASSERT_TRUE(snapshot(session) == afterStep[k]) << "redo up to step " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, UndoIntegrity, ::testing::Values(1u, 2u, 3u, 4u));

} // namespace
