#include "written_files.h"

#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <utility>

namespace bodyfit
{
namespace
{
struct Registry
{
    std::mutex mutex;
    std::vector<std::string> files;
    std::set<std::string> known;
};

Registry &registry()
{
    static Registry instance;
    return instance;
}
} // namespace

void recordFileWritten(const std::string &path)
{
    Registry &r = registry();
    const std::lock_guard<std::mutex> lock(r.mutex);
    if (r.known.insert(path).second)
        r.files.push_back(path);
}

std::vector<std::string> filesWritten()
{
    Registry &r = registry();
    const std::lock_guard<std::mutex> lock(r.mutex);
    return r.files;
}

void printFilesWritten(std::ostream &out, std::size_t listed_per_folder)
{
    const std::vector<std::string> files = filesWritten();
    // Group by folder and extension, keeping the order of first appearance.
    std::vector<std::pair<std::string, std::vector<std::string>>> groups;
    std::map<std::string, std::size_t> group_of;
    for (const std::string &file : files)
    {
        const std::filesystem::path path(file);
        const std::string key = path.parent_path().string() + "\n" + path.extension().string();
        auto [found, inserted] = group_of.emplace(key, groups.size());
        if (inserted)
            groups.emplace_back(key, std::vector<std::string>{});
        groups[found->second].second.push_back(file);
    }
    out << "files written (" << files.size() << "):\n";
    for (const auto &[key, members] : groups)
    {
        if (members.size() <= listed_per_folder)
        {
            for (const std::string &file : members)
                out << "  " << file << "\n";
            continue;
        }
        out << "  " << members.front() << "\n  ... (" << members.size() - 2 << " more like it)\n  "
            << members.back() << "\n";
    }
}
} // namespace bodyfit
