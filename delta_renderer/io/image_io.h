/* image_io.h: pictures in and out as PNG files. */
#ifndef DELTA_IMAGE_IO_H
#define DELTA_IMAGE_IO_H

#include <stddef.h>
#include <stdint.h>

/* Write an RGB/RGBA PNG via a temporary file renamed into place. 0, or -1 with a message. */
int image_write_png(const char* path, const uint8_t* pixels, int width, int height, int channels,
                    char* err, size_t errlen);

/* Read a PNG as RGBA8 (malloc'd into *pixels). 0, or -1 with a message. */
int image_read_png(const char* path, uint8_t** pixels, int* width, int* height, char* err,
                   size_t errlen);

#endif
