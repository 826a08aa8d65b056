/* json_text.cpp: text as a JSON string (json_text.h). */
#include "json_text.h"

#include <string.h>

/* Bytes of the UTF-8 sequence at s, or 0 when it is not a valid one. */
static int utf8_length(const unsigned char* s) {
  int n;
  unsigned int cp;
  if (s[0] < 0x80) return 1;
  if (s[0] >= 0xC2 && s[0] <= 0xDF) n = 2, cp = s[0] & 0x1F;
  else if (s[0] >= 0xE0 && s[0] <= 0xEF) n = 3, cp = s[0] & 0x0F;
  else if (s[0] >= 0xF0 && s[0] <= 0xF4) n = 4, cp = s[0] & 0x07;
  else return 0;
  for (int k = 1; k < n; k++) {
    if ((s[k] & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (s[k] & 0x3F);
  }
  if ((n == 3 && (cp < 0x800 || (cp >= 0xD800 && cp <= 0xDFFF))) || (n == 4 && (cp < 0x10000 || cp > 0x10FFFF)))
    return 0; /* overlong, a surrogate, or beyond Unicode */
  return n;
}

char* json_escape(const char* text, char* out, size_t outlen) {
  size_t at = 0;
  if (!outlen) return out;
  const unsigned char* s = (const unsigned char*)text;
  while (*s) {
    char piece[8];
    size_t len;
    int n = utf8_length(s);
    if (*s == '"' || *s == '\\') {
      piece[0] = '\\';
      piece[1] = (char)*s;
      len = 2;
      n = 1;
    } else if (*s < 0x20 || *s == 0x7F) {
      len = (size_t)snprintf(piece, sizeof piece, "\\u%04x", *s);
      n = 1;
    } else if (n == 0) {
      memcpy(piece, "\\ufffd", 6);
      len = 6;
      n = 1;
    } else {
      memcpy(piece, s, (size_t)n);
      len = (size_t)n;
    }
    if (at + len >= outlen) break;
    memcpy(out + at, piece, len);
    at += len;
    s += n;
  }
  out[at] = '\0';
  return out;
}

void json_put_string(FILE* f, const char* text) {
  char buf[4096];
  fputc('"', f);
  fputs(json_escape(text, buf, sizeof buf), f);
  fputc('"', f);
}
