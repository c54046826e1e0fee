#!/usr/bin/env python3
"""Writes the seed inputs of fuzz_c_api (corpus/fuzz_c_api/seed_*): byte strings
in the layout fuzz_c_api.cpp reads (see its Bytes readers, in call order), each a
meaningful call sequence the fuzzer then mutates. Run from tests/fuzz/."""
import struct

def state(s):  # fuzz_c_api: step = round(u16 / 65535 * 120), state = step / 100 - 0.1
    return struct.pack('<H', round((s + 0.1) / 1.2 * 65535))

def config(writes=(), message_size=0):
    b = bytes([len(writes)])
    for offset, value in writes:
        b += struct.pack('<HB', offset, value)
    return b + bytes([message_size])

def camera(size=None, spoil=9):  # size None: 48 x 36; else (w, h) up to 64 x 48
    b = bytes([2]) if size is None else bytes([0, size[0], size[1]])
    return b + bytes([spoil])

def create(buffer=None):  # None: artseg allocates; else (short_by, offset)
    if buffer is None:
        return bytes([1])
    short_by, offset = buffer
    return bytes([0]) + (bytes([0, short_by - 1]) if short_by else bytes([1])) + bytes([offset])

NO_SPOILS = bytes([0])
STRIDE_W = bytes([2])       # width + 2
STRIDE_SMALL = bytes([0])   # width - 1

def background(s=0.0, stride=STRIDE_W):
    return state(s) + bytes([0]) + stride + NO_SPOILS

def push(s, stride=STRIDE_W, keypoint_spoils=(), keypoints=True, mask=False):
    b = state(s) + bytes([1]) + stride + NO_SPOILS
    b += bytes([len(keypoint_spoils)])
    for index, special in keypoint_spoils:
        b += bytes([index, special])
    b += bytes([1])                      # no hand shift
    # with a mask: its stride (width + 2), then 450 fill steps of 4 over its 50 x 36 bytes
    b += (bytes([0, 2]) + bytes([3] * (50 * 36 // 4))) if mask else bytes([1])
    return b + bytes([1 if keypoints else 0])

def estimate():
    return state(0.0) + bytes([4])

def frame_state(index):
    return state(0.0) + bytes([5, index])

def frame_mask(index, stride=STRIDE_W):
    return state(0.0) + bytes([6]) + stride + bytes([index])

def mask_from_depth(s, special=None):
    return state(s) + bytes([7]) + STRIDE_W + NO_SPOILS + (bytes([0, special]) if special is not None else bytes([1]))

def opening(frames=8, **kw):
    return b''.join(push(0.9 * k / (frames - 1), **kw) for k in range(frames))

seeds = {
    'seed_door_opens': config() + camera() + create() + background() + opening() + estimate() +
                       frame_state(3) + frame_mask(7) + frame_mask(2) + mask_from_depth(0.4) + mask_from_depth(0.4, 0),
    'seed_caller_buffer': config() + camera() + create((0, 5)) + background() + opening(6) + estimate(),
    'seed_buffer_short': config() + camera() + create((1, 0)),
    'seed_call_order': config() + camera() + create() + push(0.1) + estimate() + frame_state(0) +
                       background() + estimate() + push(0.2) + estimate() + frame_mask(0),
    'seed_bad_strides': config() + camera() + create() + background(stride=STRIDE_SMALL) + background() +
                        push(0.1, stride=STRIDE_SMALL) + push(0.2, mask=True) + estimate(),
    'seed_bad_keypoints': config() + camera() + create() + background() +
                          opening(8, keypoint_spoils=((0, 0), (4, 1), (8, 2), (62, 3))) + estimate(),
    'seed_no_hand': config() + camera() + create() + background() + opening(6, keypoints=False) + estimate(),
    'seed_still_hand': config() + camera() + create() + background() + b''.join(push(0.3) for _ in range(6)) +
                       estimate(),
    'seed_config_invalid': config(writes=((8, 0), (40, 0xff), (200, 7)), message_size=20) + camera() + create(),
    # a new seed (byte 0) and 20 RANSAC iterations (byte 8): still valid
    'seed_config_valid': config(writes=((0, 0xff), (8, 20)), message_size=64) + camera() + create() +
                         background() + opening(5) + estimate(),
    'seed_odd_camera': config() + camera(size=(17, 9)) + create() + background() + opening(5) + estimate(),
    'seed_zero_camera': config() + camera(size=(0, 36)) + create(),
    # a 16384 x 16384 camera (probe sides 2, 2): memory_required > 0, create refuses a small buffer
    'seed_huge_accepted_camera': config() + camera(spoil=4) + bytes([2 + 8 * 2]),
    'seed_huge_camera': config() + camera(spoil=4) + bytes([0]) + create(),
}
for name, data in seeds.items():
    with open(f'corpus/fuzz_c_api/{name}', 'wb') as f:
        f.write(data)
    print(name, len(data))
