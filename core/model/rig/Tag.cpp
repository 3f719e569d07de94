#include "model/rig/Tag.h"

#include <algorithm>
#include <utility>

namespace mien::model
{

const Tag* TagSet::find(const std::string& name) const
{
  const auto it = std::find_if(tags_.begin(), tags_.end(), [&](const Tag& t) { return t.name == name; });
  return it == tags_.end() ? nullptr : &*it;
}

Tag* TagSet::find(const std::string& name)
{
  return const_cast<Tag*>(std::as_const(*this).find(name));
}

void TagSet::set(Tag tag)
{
  if (Tag* existing = find(tag.name))
  {
    *existing = std::move(tag);
  }
  else
  {
    tags_.push_back(std::move(tag));
  }
}

bool TagSet::remove(const std::string& name)
{
  return std::erase_if(tags_, [&](const Tag& t) { return t.name == name; }) > 0;
}

} // namespace mien::model
