#pragma once

// Header only, so that a C++ host can load the plugin by path without linking it.

#include <dlfcn.h>

#include <stdexcept>
#include <string>

#include "nbv_ompl/PlannerFactory.hpp"
#include "nbv_ompl/Plugin.h"

namespace nbv_ompl
{
/// Loads libnbv_ompl_plugins (or a library with the same entry point) by path and hands out its planner factory.
/// The library stays loaded while the loader lives; planners it created must be destroyed first.
class PluginLoader
{
public:
    /// Throws std::runtime_error naming the path and the reason: the library cannot be loaded, has no
    /// NBV_PLUGIN_ENTRY_POINT, or was built for another NBV_PLUGIN_ABI_VERSION.
    explicit PluginLoader(const std::string &library_path)
      : handle_(dlopen(library_path.c_str(), RTLD_NOW | RTLD_LOCAL))
    {
        if (handle_ == nullptr)
            throw std::runtime_error("cannot load plugin '" + library_path + "': " + dlerror());
        auto entry = reinterpret_cast<nbv_plugin_entry_point>(dlsym(handle_, NBV_PLUGIN_ENTRY_POINT));
        if (entry == nullptr)
        {
            dlclose(handle_);
            throw std::runtime_error("cannot load plugin '" + library_path + "': it has no " + NBV_PLUGIN_ENTRY_POINT +
                                     " entry point");
        }
        plugin_ = entry();
        if (plugin_ == nullptr || plugin_->abi_version != NBV_PLUGIN_ABI_VERSION)
        {
            const unsigned int version = plugin_ == nullptr ? 0u : plugin_->abi_version;
            dlclose(handle_);
            throw std::runtime_error("cannot load plugin '" + library_path + "': it has plugin ABI version " +
                                     std::to_string(version) + ", this host expects " +
                                     std::to_string(NBV_PLUGIN_ABI_VERSION));
        }
    }
    ~PluginLoader() { dlclose(handle_); }
    PluginLoader(const PluginLoader &) = delete;
    PluginLoader &operator=(const PluginLoader &) = delete;

    /// The plugin's C description: versions, planner names and descriptions.
    const nbv_plugin &plugin() const { return *plugin_; }
    /// The planner factory behind it.
    const PlannerFactory &factory() const { return *static_cast<const PlannerFactory *>(plugin_->factory()); }

private:
    void *handle_;
    const nbv_plugin *plugin_{nullptr};
};

}  // namespace nbv_ompl
