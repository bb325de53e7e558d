// The files a glTF may make vtr read: only its own folder's (issue 15 item 2).
#pragma once

#include <string>

namespace vtr {

/// Throws InputError (file `path`, key `key_path`) if a buffer or image of the glTF or GLB
/// `bytes` (read from `path`) names its data by a URI that is absolute (a leading '/', or a scheme
/// such as file:) or that leaves the glTF's folder (".." after percent-decoding). data: URIs are
/// embedded and always allowed. Text that is not a glTF is left for the loader to refuse.
void check_gltf_uris(const std::string& bytes, const std::string& path,
                     const std::string& key_path);

/// The relative, percent-decoded form of a glTF URI, or "" if it is absolute or leaves its
/// folder. data: URIs are returned as they are.
std::string confined_gltf_uri(const std::string& uri);

}  // namespace vtr
