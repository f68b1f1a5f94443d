// A shared library without the plugin entry point: loading it must be refused.
extern "C" int not_a_gaitcont_plugin() { return 42; }
