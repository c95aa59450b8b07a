# Command-line programs
