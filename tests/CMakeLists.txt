# End-to-end tests of the bboe executable.
