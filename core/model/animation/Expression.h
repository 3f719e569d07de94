#pragma once
// Compound expressions (whole-face actions at one instant) and the library that holds them.
// Values are kept by primitive *name*, so an expression survives reordering or adding muscles;
// names the rig does not know are kept too (and reported), never dropped.

#include "model/rig/Primitive.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mien::model
{

struct Expression
{
  std::string name;
  std::string description;
  std::vector<std::string> tags;
  std::map<std::string, float> values; // primitive name -> value; absent means the default

  bool operator==(const Expression&) const = default;
};

// The pose an expression asks for: defaults, overridden by the values it names. Names the set
// does not know are appended to `unknown` when given.
PrimitiveValues toValues(const Expression& expression, const PrimitiveSet& primitives,
                         std::vector<std::string>* unknown = nullptr);
// An expression holding every primitive whose value differs from its default.
Expression fromValues(std::string name, const PrimitiveValues& values, const PrimitiveSet& primitives);

// Weighted sum of expressions (missing values count as 0, i.e. no action), times intensity.
Expression blend(std::string name, const std::vector<std::pair<const Expression*, float>>& parts,
                 float intensity = 1.0f);
// Left and right swapped by the rig's pairing (muscle partners, eye and lid pairs); yaw angles
// change sign. Values of unknown primitives are copied unchanged.
Expression mirrored(const Expression& expression, const PrimitiveSet& primitives, std::string name);

class ExpressionLibrary
{
public:
  const std::vector<Expression>& expressions() const { return expressions_; }
  int size() const { return static_cast<int>(expressions_.size()); }
  const Expression* find(const std::string& name) const;

  // Each throws std::invalid_argument (and changes nothing) on an empty or taken name, or on a
  // name that is not there.
  void add(Expression expression);
  void insert(int index, Expression expression);
  void remove(const std::string& name);
  void rename(const std::string& from, const std::string& to);
  void replace(const std::string& name, Expression expression);
  // Adds a copy named `newName` (or "<name> copy", "<name> copy 2", ... when empty) and
  // returns its name.
  std::string duplicate(const std::string& name, std::string newName = {});
  int indexOf(const std::string& name) const; // -1 when absent

  bool operator==(const ExpressionLibrary&) const = default;

private:
  void checkNewName(const std::string& name) const;
  std::vector<Expression> expressions_;
};

} // namespace mien::model
