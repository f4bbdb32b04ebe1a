#include "pneuma/core/plugin_loader.hpp"

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

namespace pneuma {

namespace fs = std::filesystem;

struct PluginLibrary::Impl {
  boost::dll::shared_library lib;
};

PluginLibrary::~PluginLibrary() {
  types_.clear();  // the factories' code lives in the library
}

const BlockType* PluginLibrary::find(const std::string& type) const {
  for (const auto& t : types_)
    if (t.name == type) return &t;
  return nullptr;
}

std::unique_ptr<PluginLibrary> PluginLibrary::load(const std::string& path) {
  std::unique_ptr<PluginLibrary> p(new PluginLibrary());
  p->impl_ = std::make_unique<Impl>();
  p->path_ = path;
  std::error_code ec;
  p->impl_->lib.load(path, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local, ec);
  if (ec) {
    const char* err = nullptr;
    (void)err;
    throw std::runtime_error("cannot load plugin '" + path + "': " + ec.message());
  }
  if (!p->impl_->lib.has("pneuma_plugin_entry"))
    throw std::runtime_error("'" + path + "' is not a pneuma plugin: it exports no pneuma_plugin_entry");
  auto entry_fn = p->impl_->lib.get<const PluginEntry*()>("pneuma_plugin_entry");
  const PluginEntry* e = entry_fn();
  if (e == nullptr) throw std::runtime_error("plugin '" + path + "' returned no entry record");
  if (e->abi_version != PNEUMA_ABI_VERSION) {
    std::ostringstream os;
    os << "plugin ABI mismatch: '" << path << "' was built for ABI version " << e->abi_version
       << ", this pneuma has ABI version " << PNEUMA_ABI_VERSION << "; rebuild the plugin";
    throw std::runtime_error(os.str());
  }
  if (e->interface_hash != interface_hash()) {
    std::ostringstream os;
    os << "plugin interface mismatch: '" << path << "' has interface hash " << std::hex << e->interface_hash
       << ", expected " << interface_hash() << " (built with another compiler or pneuma headers); rebuild it";
    throw std::runtime_error(os.str());
  }
  p->name_ = e->name ? e->name : "";
  p->version_ = e->version ? e->version : "";
  Registry reg;
  e->register_types(reg);
  p->types_ = std::move(reg.types());
  return p;
}

PluginLoader::PluginLoader(std::vector<std::string> search_paths) : paths_(std::move(search_paths)) {
  if (const char* env = std::getenv("PNEUMA_PLUGIN_PATH")) {
    std::string s = env;
    std::size_t start = 0;
    while (start <= s.size()) {
      std::size_t end = s.find(':', start);
      if (end == std::string::npos) end = s.size();
      if (end > start) paths_.push_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
  std::error_code ec;
  auto exe = boost::dll::program_location(ec);
  if (!ec) paths_.push_back((fs::path(exe.string()).parent_path().parent_path() / "plugins").string());
}

std::optional<std::string> PluginLoader::locate(const std::string& lib) const {
  for (const auto& dir : paths_) {
    fs::path p = fs::path(dir) / ("pneuma_" + lib + ".so");
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return std::nullopt;
}

PluginLibrary& PluginLoader::get(const std::string& lib) {
  if (auto it = libs_.find(lib); it != libs_.end()) return *it->second;
  auto path = locate(lib);
  if (!path) {
    std::string where;
    for (const auto& d : paths_) where += (where.empty() ? "" : ", ") + d;
    throw std::runtime_error("missing plugin file: no pneuma_" + lib + ".so in the plugin search path (" + where +
                             "); add its folder to plugin_paths or PNEUMA_PLUGIN_PATH");
  }
  auto loaded = PluginLibrary::load(*path);
  auto& ref = *loaded;
  libs_.emplace(lib, std::move(loaded));
  return ref;
}

std::vector<std::string> PluginLoader::available() const {
  std::set<std::string> names;
  for (const auto& dir : paths_) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string f = it->path().filename().string();
      if (f.size() > 10 && f.rfind("pneuma_", 0) == 0 && f.ends_with(".so")) names.insert(f.substr(7, f.size() - 10));
    }
  }
  return {names.begin(), names.end()};
}

std::vector<PluginLibrary*> PluginLoader::load_all(std::vector<std::string>* errors) {
  std::vector<PluginLibrary*> out;
  for (const auto& name : available()) {
    try {
      out.push_back(&get(name));
    } catch (const std::exception& e) {
      if (errors) errors->push_back(e.what());
    }
  }
  return out;
}

}  // namespace pneuma
