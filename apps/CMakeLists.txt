# The programs a user runs: each is a main() over the libraries of app/ and ui/.
add_subdirectory(northfinder)
add_subdirectory(northfinder-cli)
