/* The plugin's plain C entry point: a host that dlopen()s libnbv_ompl_plugins finds everything through one symbol,
 * NBV_PLUGIN_ENTRY_POINT, without knowing any C++ symbol of the library. C hosts can list the planners; C++ hosts
 * built against the same headers get the nbv_ompl::PlannerFactory behind them (nbv_ompl/PluginLoader.hpp does
 * this for them). */
#ifndef NBV_OMPL_PLUGIN_H
#define NBV_OMPL_PLUGIN_H

#ifdef __cplusplus
extern "C"
{
#endif

/** Raised whenever the layout of nbv_plugin or of nbv_ompl::PlannerFactory changes (2: the factory seeds planners
 * and makes the gain objective). */
#define NBV_PLUGIN_ABI_VERSION 2u
/** The name to pass to dlsym(). */
#define NBV_PLUGIN_ENTRY_POINT "nbv_explore_plugin"

    /** What the plugin library offers. Every pointer stays valid while the library is loaded. */
    typedef struct nbv_plugin
    {
        /** NBV_PLUGIN_ABI_VERSION of the library; a host must not use the rest when it differs from its own. */
        unsigned int abi_version;
        /** The library's version, "major.minor.patch". */
        const char *library_version;
        /** The number of planners. */
        unsigned int planner_count;
        /** The name of planner `index` (the name the factory creates it by), or NULL past the end. */
        const char *(*planner_name)(unsigned int index);
        /** Its one-line description, or NULL past the end. */
        const char *(*planner_description)(unsigned int index);
        /** The nbv_ompl::PlannerFactory, as an opaque pointer for C; C++ hosts cast it back. */
        const void *(*factory)(void);
    } nbv_plugin;

    /** The plugin's description; the function NBV_PLUGIN_ENTRY_POINT names. */
    const nbv_plugin *nbv_explore_plugin(void);

    /** The type of nbv_explore_plugin, for the result of dlsym(). */
    typedef const nbv_plugin *(*nbv_plugin_entry_point)(void);

#ifdef __cplusplus
}
#endif

#endif /* NBV_OMPL_PLUGIN_H */
