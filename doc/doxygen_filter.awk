# SPDX-License-Identifier: GPL-3.0-or-later
# doxygen's INPUT_FILTER for fiv's headers (doc/Doxyfile): the headers are commented in plain C, /* */,
# and doxygen reads only /** */ blocks. This filter hands doxygen each header with its comments marked,
# so that the headers themselves stay as they are written:
#   - the SPDX line is left alone;
#   - the first other comment describes the file (@file added before its closing */);
#   - a comment that opens a line documents the declaration after it (/* -> /**), and with it the
#     declarations that follow with no blank line between (the headers' init/clear pairs and families
#     under one comment): outside braces, such a block is a doxygen member group (/**@{*/ ... /**@}*/,
#     the blank line that ends it replaced, so the line count is kept), whose comment DISTRIBUTE_GROUP_DOC
#     gives to each member;
#   - a comment after code on its line documents that code (/* -> /**<: a member, a macro, a value).
# A "/*" inside a comment ("src/*.c") is text. Lines keep their numbers, so warnings name the header's
# own lines.
BEGIN { in_comment = 0; file_described = 0; closing_file_comment = 0; depth = 0; group_open = 0; cpp = 0; guarded = 0 }
{
    line = $0
    out = ""
    code = ""
    if (FNR == 1 && line ~ /SPDX-License-Identifier/) { print; next }
    if (line ~ /^[ \t]*$/ && !in_comment && depth == 0 && group_open) { print "/**@}*/"; group_open = 0; next }
    # conditional code (#ifdef __cplusplus ...; not the include guard) holds no group: doxygen's
    # preprocessor drops what it does not define, and a group would lose one of its ends
    if (!in_comment && line ~ /^#[ \t]*if/) { if (guarded) cpp++; else guarded = 1 }
    if (!in_comment && line ~ /^#[ \t]*endif/ && cpp > 0) cpp--
    while (length(line) > 0) {
        if (in_comment) {
            i = index(line, "*/")
            if (!i) { out = out line; line = ""; break }
            close_mark = closing_file_comment ? " @file */" : "*/"
            out = out substr(line, 1, i - 1) close_mark
            line = substr(line, i + 2)
            in_comment = 0
            closing_file_comment = 0
            continue
        }
        i = index(line, "/*")
        if (!i) { out = out line; code = code line; line = ""; break }
        before = substr(line, 1, i - 1)
        code = code before
        rest = substr(line, i + 2)
        next_char = substr(rest, 1, 1)
        if (next_char == "*" || next_char == "!") mark = "/*" # already doxygen's
        else if (out before ~ /^[ \t]*$/) {
            mark = "/**"
            if (!file_described) { file_described = 1; closing_file_comment = 1 }
            else if (depth == 0 && cpp == 0 && !group_open) { mark = "/**@{*/ /**"; group_open = 1 }
        } else mark = "/**<"
        out = out before mark
        line = rest
        in_comment = 1
    }
    # braces outside comments, but not extern "C"'s (its "{" and the lone "}" that closes it)
    if (code !~ /^extern "C" \{/ && !(depth == 0 && code ~ /^\}[ \t]*$/)) {
        depth += gsub(/\{/, "{", code) - gsub(/\}/, "}", code)
    }
    print out
}
END { if (group_open) print "/**@}*/" }
