#include "atomic_file.h"
#include "written_files.h"
#include "bodyfit_error.h"

#include <cstdio>
#include <filesystem>
#include <system_error>
#include <unistd.h>

namespace bodyfit
{
AtomicFileWriter::AtomicFileWriter(const std::string &path)
    : path_(path), temporary_path_(path + ".tmp." + std::to_string(::getpid()))
{
    stream_.open(temporary_path_, std::ios::binary | std::ios::trunc);
    if (!stream_)
        throw InputError("cannot open '" + temporary_path_ + "' for writing (does the folder exist and is it writable?)");
}

AtomicFileWriter::~AtomicFileWriter()
{
    if (!committed_)
    {
        stream_.close();
        std::remove(temporary_path_.c_str());
    }
}

void AtomicFileWriter::commit()
{
    stream_.flush();
    const bool written = static_cast<bool>(stream_);
    stream_.close();
    if (!written || stream_.fail())
        throw InputError("writing '" + path_ + "' failed (disk full?); the file was not written");
    std::error_code error;
    std::filesystem::rename(temporary_path_, path_, error);
    if (error)
        throw InputError("cannot rename '" + temporary_path_ + "' to '" + path_ + "': " + error.message());
    committed_ = true;
    recordFileWritten(path_);
}

void createDirectories(const std::string &path)
{
    std::error_code error;
    std::filesystem::create_directories(path, error);
    if (error)
        throw InputError("cannot create output folder '" + path + "': " + error.message());
}
} // namespace bodyfit
