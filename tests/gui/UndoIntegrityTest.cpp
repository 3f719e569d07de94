// Undo integrity: long random sequences of every kind of edit (pose, muscles, tags, library,
// keys; some merged as drags), then undo all -> exactly the start, redo all -> exactly the end.

#include "DefaultFace.h"
#include "RigEdits.h"
#include "Session.h"

#include <gtest/gtest.h>

#include <random>

namespace
{

using mien::gui::DocumentParts;
using mien::gui::Session;

struct Snapshot
{
  mien::Document document;
  mien::Expression pose;
  bool operator==(const Snapshot&) const = default;
};

Snapshot snapshot(const Session& s)
{
  return {s.document(), s.pose()};
}

// One random edit of a random kind, through the same session calls the docks use.
void randomEdit(Session& session, std::mt19937& rng, int mergeId)
{
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  const mien::PrimitiveSet primitives = session.primitives();
  switch (pick(7))
  {
    case 0: // a primitive
    {
      const mien::PrimitiveInfo& info = primitives[pick(primitives.size())];
      session.setPrimitive(info.name, info.usualMin + unit(rng) * (info.usualMax - info.usualMin), mergeId);
      break;
    }
    case 1: // move a muscle (symmetric, as the editor does)
    {
      mien::Rig rig = session.face().rig;
      const int m = pick(static_cast<int>(rig.muscles.size()));
      rig.muscles[static_cast<size_t>(m)].head += Eigen::Vector3f(unit(rng) - 0.5f, unit(rng) - 0.5f, 0) * 0.01f;
      rig.muscles[static_cast<size_t>(m)].zoneDegrees = 20 + 40 * unit(rng);
      mien::followPartner(rig, m);
      session.setRig(std::move(rig), "Move muscle", mergeId);
      break;
    }
    case 2: // add or delete a muscle
    {
      mien::Rig rig = session.face().rig;
      if (rig.muscles.size() > 10 && unit(rng) < 0.5f)
      {
        rig.muscles.erase(rig.muscles.begin() + pick(static_cast<int>(rig.muscles.size())));
      }
      else
      {
        mien::LinearMuscle m = rig.muscles.front();
        m.name = "Extra_" + std::to_string(rng());
        m.mirror.clear();
        rig.muscles.push_back(m);
      }
      session.setRig(std::move(rig), "Add or delete muscle");
      break;
    }
    case 3: // paint a tag
    {
      mien::TagSet tags = session.face().tags;
      std::vector<int> vertices;
      std::vector<float> strength;
      const int start = pick(session.face().mesh.vertexCount() - 50);
      for (int v = start; v < start + 30; ++v)
      {
        vertices.push_back(v);
        strength.push_back(unit(rng));
      }
      mien::paintTag(tags, unit(rng) < 0.5f ? "jaw" : "cheek", vertices, strength, unit(rng) < 0.3f);
      session.setTags(std::move(tags), "Paint", mergeId);
      break;
    }
    case 4: // the library
    {
      mien::ExpressionLibrary library = session.document().library;
      if (library.size() > 3 && unit(rng) < 0.4f)
      {
        library.remove(library.expressions()[static_cast<size_t>(pick(library.size()))].name);
      }
      else if (library.size() > 0 && unit(rng) < 0.5f)
      {
        library.rename(library.expressions()[static_cast<size_t>(pick(library.size()))].name, "Renamed " + std::to_string(rng()));
      }
      else
      {
        library.add(mien::fromValues("New " + std::to_string(rng()), session.poseValues(), primitives));
      }
      session.setLibrary(std::move(library), "Library");
      break;
    }
    case 5: // keys
    {
      if (session.document().clips.empty())
      {
        session.setClips({mien::Clip{"Clip", 30.0, {}}}, "New clip");
        break;
      }
      mien::Clip clip = session.document().clips.front();
      mien::Curve& curve = clip.curves[primitives[pick(primitives.size())].name];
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
        curve.insertKey(mien::Key{pick(60) / 30.0, unit(rng)});
      }
      session.setClip(0, std::move(clip), "Keys", mergeId);
      break;
    }
    default: // a rename across rig, library, clips and pose in one edit
    {
      mien::Rig rig = session.face().rig;
      const int m = pick(static_cast<int>(rig.muscles.size()));
      const std::string from = rig.muscles[static_cast<size_t>(m)].name;
      const std::string to = "Renamed_" + std::to_string(rng());
      DocumentParts parts;
      parts.library = session.document().library;
      parts.clips = session.document().clips;
      parts.pose = session.pose();
      mien::renameReferences(from, to, *parts.library, *parts.clips, *parts.pose);
      rig.muscles[static_cast<size_t>(m)].name = to;
      for (mien::LinearMuscle& other : rig.muscles)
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

TEST_P(UndoIntegrity, UndoAllGivesTheStartAndRedoAllTheEnd)
{
  Session session;
  session.replaceDocument(mien::defaultDocument(), {});
  std::mt19937 rng(GetParam());
  const Snapshot start = snapshot(session);
  int mergeId = 0;
  for (int i = 0; i < 300; ++i)
  {
    // Runs of edits sharing a merge id, like drags; the rest single edits.
    if (i % 10 == 0)
    {
      mergeId = (rng() % 2 == 0) ? Session::newMergeId() : 0;
    }
    randomEdit(session, rng, mergeId);
  }
  const Snapshot end = snapshot(session);
  ASSERT_NE(start, end);
  ASSERT_GT(session.undoStack()->count(), 20);
  EXPECT_LT(session.undoStack()->count(), 300) << "merged edits are one step each";
  while (session.undoStack()->canUndo())
  {
    session.undoStack()->undo();
  }
  EXPECT_TRUE(snapshot(session) == start);
  EXPECT_FALSE(session.isModified());
  while (session.undoStack()->canRedo())
  {
    session.undoStack()->redo();
  }
  EXPECT_TRUE(snapshot(session) == end);
}

INSTANTIATE_TEST_SUITE_P(Seeds, UndoIntegrity, ::testing::Values(1u, 2u, 3u, 4u));

} // namespace
