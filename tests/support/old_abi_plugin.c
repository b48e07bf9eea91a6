/* A plugin built for NBV_PLUGIN_ABI_VERSION 1, before the factory could seed planners: a host of today's headers
 * must refuse it rather than call through a vtable of another layout. */
#include <stddef.h>

#include "nbv_ompl/Plugin.h"

const nbv_plugin *nbv_explore_plugin(void)
{
    static const nbv_plugin plugin = {1u, "0.0.0", 0u, NULL, NULL, NULL};
    return &plugin;
}
