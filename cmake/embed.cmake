# SPDX-License-Identifier: GPL-3.0-or-later
# Writes the file IN as a NUL-terminated C string array to OUT (used for Table 1).
file(READ ${IN} content HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${content}")
file(WRITE ${OUT} "/* Generated from data/butlin_woodhouse_table1.csv by cmake/embed.cmake. */\n"
     "const char fiv_table1_csv[] = {${bytes}0x00};\n"
     "const char fiv_table1_name[] = \"data/butlin_woodhouse_table1.csv\";\n")
