"""Drops files on an X window the way a file manager does (the XDND protocol, version 5), so the
trainer's drag-and-drop (glfwSetDropCallback) is tested under Xvfb, where no file manager runs.

Usage: xdnd_drop.py WINDOW_ID X Y PATH...   (X, Y: root coordinates inside the window)
Exits non-zero, saying why, when the target never asks for the data or never finishes.
"""
import sys
import time

from Xlib import X, Xatom, display, protocol


def client_message(d, target, kind, data):
    event = protocol.event.ClientMessage(
        window=target, client_type=d.intern_atom(kind), data=(32, (data + [0] * 5)[:5]))
    target.send_event(event, event_mask=X.NoEventMask)
    d.flush()


def wait_for(d, source, predicate, seconds, what):
    end = time.time() + seconds
    while time.time() < end:
        while d.pending_events():
            event = d.next_event()
            result = predicate(event)
            if result:
                return event
        time.sleep(0.01)
    sys.exit(f"xdnd_drop: the target never {what}")


def main():
    window_id, x, y = int(sys.argv[1], 0), int(sys.argv[2]), int(sys.argv[3])
    uris = "".join(f"file://{p}\r\n" for p in sys.argv[4:]).encode()
    d = display.Display()
    target = d.create_resource_object("window", window_id)
    source = d.screen().root.create_window(0, 0, 1, 1, 0, X.CopyFromParent)
    uri_list, selection = d.intern_atom("text/uri-list"), d.intern_atom("XdndSelection")
    copy = d.intern_atom("XdndActionCopy")
    source.set_selection_owner(selection, X.CurrentTime)
    client_message(d, target, "XdndEnter", [source.id, 5 << 24, uri_list])
    client_message(d, target, "XdndPosition", [source.id, 0, (x << 16) | y, X.CurrentTime, copy])
    status = d.intern_atom("XdndStatus")
    wait_for(d, source, lambda e: e.type == X.ClientMessage and e.client_type == status, 5,
             "answered XdndPosition")
    client_message(d, target, "XdndDrop", [source.id, 0, X.CurrentTime])
    request = wait_for(d, source, lambda e: e.type == X.SelectionRequest, 5, "asked for the files")
    request.requestor.change_property(request.property, uri_list, 8, uris)
    notify = protocol.event.SelectionNotify(
        time=request.time, requestor=request.requestor, selection=request.selection,
        target=request.target, property=request.property)
    request.requestor.send_event(notify)
    d.flush()
    finished = d.intern_atom("XdndFinished")
    wait_for(d, source, lambda e: e.type == X.ClientMessage and e.client_type == finished, 5,
             "finished the drop")


if __name__ == "__main__":
    main()
