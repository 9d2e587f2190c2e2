"""The port `inspect serve` listens on: a TCP front for the Foxglove SDK's server that accepts the
Foxglove WebSocket protocol under both of its names (no rclpy here).

The SDK's server takes the subprotocol `foxglove.sdk.v1` only; Lichtblick and older Foxglove
apps ask for `foxglove.websocket.v1`, the same protocol under its earlier name. The front reads
each client's opening handshake, names the protocol as the SDK expects, passes the request to
the SDK's server (on a loopback port of its own), names it back in the answer as the client
asked, and from then on relays the bytes untouched: the WebSocket accept key does not depend on
the subprotocol, and the frames that follow are the same in both.
"""
import re
import socket
import threading

SDK_NAME = 'foxglove.sdk.v1'
SUBPROTOCOLS = (SDK_NAME, 'foxglove.websocket.v1')   # the names a client may ask for
HEADER_END = b'\r\n\r\n'
HEADER_MAX = 65536
HANDSHAKE_TIMEOUT = 30.0   # s for a client's (or the SDK's) handshake
_PROTOCOL = re.compile(rb'^(sec-websocket-protocol:[ \t]*)([^\r\n]*)', re.I | re.M)


def _read_header(sock):
    """(the header block up to and including the blank line, the bytes after it); ValueError
    if the peer closed first or sent too much."""
    data = b''
    while HEADER_END not in data:
        chunk = sock.recv(4096)
        if not chunk or len(data) > HEADER_MAX:
            raise ValueError('no complete HTTP header')
        data += chunk
    end = data.index(HEADER_END) + len(HEADER_END)
    return data[:end], data[end:]


def offered(header):
    """The subprotocols a client's handshake asks for, in its order."""
    return [name.strip().decode('latin-1') for match in _PROTOCOL.finditer(header)
            for name in match.group(2).split(b',') if name.strip()]


def chosen(header):
    """The name of the Foxglove protocol a client asks for (the SDK's own first), or None."""
    names = offered(header)
    return next((name for name in SUBPROTOCOLS if name in names), None)


def rename(header, name):
    """`header` with its Sec-WebSocket-Protocol value(s) replaced by `name`."""
    return _PROTOCOL.sub(lambda m: m.group(1) + name.encode('latin-1'), header)


def _pump(source, sink):
    try:
        while True:
            data = source.recv(65536)
            if not data:
                break
            sink.sendall(data)
    except OSError:
        pass
    finally:
        for sock, how in ((sink, socket.SHUT_WR), (source, socket.SHUT_RD)):
            try:
                sock.shutdown(how)
            except OSError:
                pass


class Front:
    """Listens on (host, port) and relays each connection to the SDK's server on
    127.0.0.1:upstream_port, renaming the subprotocol in the handshake. OSError if the port
    cannot be bound."""

    def __init__(self, host, port, upstream_port, say=None):
        self.upstream = ('127.0.0.1', upstream_port)
        self.say = say or (lambda text: None)
        self._listener = socket.create_server((host, port), reuse_port=False)
        self.port = self._listener.getsockname()[1]
        self._open = set()
        self._lock = threading.Lock()
        self._stopped = False

    def start(self):
        threading.Thread(target=self._accept, name='serve_front', daemon=True).start()
        return self

    def stop(self):
        self._stopped = True
        try:
            self._listener.shutdown(socket.SHUT_RDWR)
        except OSError:
            pass
        self._listener.close()
        with self._lock:
            sockets, self._open = list(self._open), set()
        for sock in sockets:
            sock.close()

    def _accept(self):
        while not self._stopped:
            try:
                client, _ = self._listener.accept()
            except OSError:
                return
            threading.Thread(target=self._connection, args=(client,), daemon=True).start()

    def _track(self, *socks):
        with self._lock:
            if self._stopped:
                raise OSError('stopped')
            self._open.update(socks)

    def _connection(self, client):
        upstream = None
        try:
            self._track(client)
            client.settimeout(HANDSHAKE_TIMEOUT)
            request, rest = _read_header(client)
            name = chosen(request)
            if name is not None and name != SDK_NAME:
                request = rename(request, SDK_NAME)
            upstream = socket.create_connection(self.upstream, timeout=HANDSHAKE_TIMEOUT)
            self._track(upstream)
            upstream.sendall(request + rest)
            answer, after = _read_header(upstream)
            if name is not None and name != SDK_NAME:
                answer = rename(answer, name)
            client.sendall(answer + after)
            client.settimeout(None)
            upstream.settimeout(None)
        except (OSError, ValueError) as err:
            self.say(f'a client connection failed during its handshake: {err}')
            for sock in (client, upstream):
                if sock is not None:
                    sock.close()
            return
        back = threading.Thread(target=_pump, args=(upstream, client), daemon=True)
        back.start()
        _pump(client, upstream)
        back.join()
        with self._lock:
            self._open.difference_update((client, upstream))
        client.close()
        upstream.close()
