/* A plain C host: loads the plugin by path and lists its planners through the C entry point. */
#include <dlfcn.h>
#include <stdio.h>

#include "nbv_ompl/Plugin.h"

int main(int argc, char **argv)
{
    if (argc != 2)
    {
        fprintf(stderr, "usage: plugin_c_host LIBRARY\n");
        return 2;
    }
    void *library = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (library == NULL)
    {
        fprintf(stderr, "plugin_c_host: %s\n", dlerror());
        return 1;
    }
    nbv_plugin_entry_point entry = (nbv_plugin_entry_point)dlsym(library, NBV_PLUGIN_ENTRY_POINT);
    if (entry == NULL || entry()->abi_version != NBV_PLUGIN_ABI_VERSION)
    {
        fprintf(stderr, "plugin_c_host: %s is not an nbv_explore plugin of ABI %u\n", argv[1], NBV_PLUGIN_ABI_VERSION);
        return 1;
    }
    const nbv_plugin *plugin = entry();
    printf("nbv_explore %s, %u planners\n", plugin->library_version, plugin->planner_count);
    for (unsigned int i = 0; plugin->planner_name(i) != NULL; ++i)
        printf("%s: %s\n", plugin->planner_name(i), plugin->planner_description(i));
    dlclose(library);
    return 0;
}
