# The io layer: the JSON forms of the results (io/json.h).
gaitcont_add_test(json_test json_test.cc)
