// A valid shared library that is not a plugin: it exports a function, but no entry point.
extern "C" __attribute__((visibility("default"))) int sot_plugin_entry_v0() { return 0; }
