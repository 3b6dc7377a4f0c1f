# The pose library: profiles, their JSON files (schemas 1 and 2) and the store's failure rules
# (damaged files left untouched, atomic saves with a .bak, full disk, read-only directory).
spoonful_add_test(NAME tst_profiles SOURCES tst_profiles.cpp LIBS spoonful_core)
