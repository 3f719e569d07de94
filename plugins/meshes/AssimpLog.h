#pragma once
// Assimp's log during one import, gathered for the import's warnings instead of printed (or
// lost): while an AssimpLog lives, Assimp's global DefaultLogger is ours, and its warnings and
// errors are kept; debug and info messages are dropped. Imports through Assimp take turns (the
// logger is global to the process), which an AssimpLog enforces.

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace mien::meshes
{

class AssimpLog
{
public:
  AssimpLog();
  ~AssimpLog();
  AssimpLog(const AssimpLog&) = delete;
  AssimpLog& operator=(const AssimpLog&) = delete;

  // "<name>: Assimp: <message>" for each warning and error so far (at most 20, then a count).
  std::vector<std::string> warnings(const std::string& name) const;

  struct Messages; // what the logger writes into

private:
  std::unique_lock<std::mutex> turn_;
  std::shared_ptr<Messages> messages_;
};

} // namespace mien::meshes
