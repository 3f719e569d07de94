#include "model/animation/Expression.h"

#include <stdexcept>

namespace mien::model
{

PrimitiveValues toValues(const Expression& expression, const PrimitiveSet& primitives,
                         std::vector<std::string>* unknown)
{
  PrimitiveValues values = primitives.defaults();
  for (const auto& [name, value] : expression.values)
  {
    if (const auto index = primitives.find(name))
    {
      values[static_cast<size_t>(*index)] = value;
    }
    else if (unknown != nullptr)
    {
      unknown->push_back(name);
    }
  }
  return values;
}

Expression fromValues(std::string name, const PrimitiveValues& values, const PrimitiveSet& primitives)
{
  Expression expression;
  expression.name = std::move(name);
  for (int i = 0; i < primitives.size() && i < static_cast<int>(values.size()); ++i)
  {
    if (values[static_cast<size_t>(i)] != primitives[i].defaultValue)
    {
      expression.values[primitives[i].name] = values[static_cast<size_t>(i)];
    }
  }
  return expression;
}

Expression blend(std::string name, const std::vector<std::pair<const Expression*, float>>& parts, float intensity)
{
  Expression result;
  result.name = std::move(name);
  for (const auto& [expression, weight] : parts)
  {
    for (const auto& [primitive, value] : expression->values)
    {
      result.values[primitive] += weight * value;
    }
  }
  for (auto& [primitive, value] : result.values)
  {
    value *= intensity;
  }
  return result;
}

Expression mirrored(const Expression& expression, const PrimitiveSet& primitives, std::string name)
{
  Expression result = expression;
  result.name = std::move(name);
  result.values.clear();
  for (const auto& [primitive, value] : expression.values)
  {
    if (const auto index = primitives.find(primitive))
    {
      const PrimitiveInfo& info = primitives[*index];
      result.values[info.mirror] = info.mirrorSign * value;
    }
    else
    {
      result.values[primitive] = value;
    }
  }
  return result;
}

const Expression* ExpressionLibrary::find(const std::string& name) const
{
  const int index = indexOf(name);
  return index < 0 ? nullptr : &expressions_[static_cast<size_t>(index)];
}

int ExpressionLibrary::indexOf(const std::string& name) const
{
  for (size_t i = 0; i < expressions_.size(); ++i)
  {
    if (expressions_[i].name == name)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

void ExpressionLibrary::checkNewName(const std::string& name) const
{
  if (name.empty())
  {
    throw std::invalid_argument("an expression needs a name");
  }
  if (indexOf(name) >= 0)
  {
    throw std::invalid_argument("there is already an expression named \"" + name + "\"");
  }
}

void ExpressionLibrary::add(Expression expression)
{
  insert(size(), std::move(expression));
}

void ExpressionLibrary::insert(int index, Expression expression)
{
  checkNewName(expression.name);
  if (index < 0 || index > size())
  {
    throw std::invalid_argument("expression index " + std::to_string(index) + " out of range");
  }
  expressions_.insert(expressions_.begin() + index, std::move(expression));
}

void ExpressionLibrary::remove(const std::string& name)
{
  const int index = indexOf(name);
  if (index < 0)
  {
    throw std::invalid_argument("no expression named \"" + name + "\"");
  }
  expressions_.erase(expressions_.begin() + index);
}

void ExpressionLibrary::rename(const std::string& from, const std::string& to)
{
  const int index = indexOf(from);
  if (index < 0)
  {
    throw std::invalid_argument("no expression named \"" + from + "\"");
  }
  if (from == to)
  {
    return;
  }
  checkNewName(to);
  expressions_[static_cast<size_t>(index)].name = to;
}

void ExpressionLibrary::replace(const std::string& name, Expression expression)
{
  const int index = indexOf(name);
  if (index < 0)
  {
    throw std::invalid_argument("no expression named \"" + name + "\"");
  }
  if (expression.name != name)
  {
    checkNewName(expression.name);
  }
  expressions_[static_cast<size_t>(index)] = std::move(expression);
}

std::string ExpressionLibrary::duplicate(const std::string& name, std::string newName)
{
  const Expression* source = find(name);
  if (source == nullptr)
  {
    throw std::invalid_argument("no expression named \"" + name + "\"");
  }
  if (newName.empty())
  {
    newName = name + " copy";
    for (int n = 2; indexOf(newName) >= 0; ++n)
    {
      newName = name + " copy " + std::to_string(n);
    }
  }
  Expression copy = *source;
  copy.name = newName;
  insert(indexOf(name) + 1, std::move(copy));
  return newName;
}

} // namespace mien::model
