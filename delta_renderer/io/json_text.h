/* json_text.h: text as a JSON string, whatever bytes it holds (a scene's name comes from its
 * file): quotes, backslashes and control bytes escaped, valid UTF-8 kept, any other byte as
 * U+FFFD, so every JSON file the programs write parses. */
#ifndef DELTA_JSON_TEXT_H
#define DELTA_JSON_TEXT_H

#include <stddef.h>
#include <stdio.h>

/* The escaped text, without the quotes, into out (cut short, never mid-escape, if it does not
 * fit). Returns out. */
char* json_escape(const char* text, char* out, size_t outlen);

/* fputs of "text", quoted and escaped. */
void json_put_string(FILE* f, const char* text);

#endif
