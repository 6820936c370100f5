#!/usr/bin/env bash
# A DDS Security keystore in the SROS2 layout, made with openssl alone (no ros2 CLI):
#
#   examples/sros2-keystore.sh KEYSTORE ENCLAVE[=ROLE] [ENCLAVE[=ROLE] ...]
#   e.g. examples/sros2-keystore.sh /tmp/keys /v2x_emu /v2x_channel=channel /v2x_nodes=nodes /observer=observer
#
# ROLE says what the enclave may publish (every enclave may subscribe to everything):
#   all       every topic (the default; `run`, which is channel and nodes in one process)
#   channel   the channel's topics only: /v2x/scenario, /v2x/membership, /v2x/heartbeat,
#             /v2x/<node>/downlink, /v2x/<node>/rx, /v2x/channel/stats, /v2x/markers, /clock
#   nodes     a node process's topics only: /v2x/uplink, /v2x/heartbeat, /v2x/<node>/state
#   observer  nothing of the run (echo, a viewer)
# plus, for every role, the ROS 2 graph topics (ros_discovery_info, /parameter_events,
# /rosout). So in a split run only the channel's enclave may write the channel's topics.
#
# Then run every process with
#   ROS_SECURITY_KEYSTORE=KEYSTORE ROS_SECURITY_ENABLE=true ROS_SECURITY_STRATEGY=Enforce
# and ROS_SECURITY_ENCLAVE_OVERRIDE=ENCLAVE (or `--enclave ENCLAVE`) per process;
# v2x-emu's default enclave is /v2x_emu.
#
# Layout (what sros2 `create_keystore` / `create_enclave` make):
#   KEYSTORE/public/{ca,identity_ca,permissions_ca}.cert.pem     one CA for both roles
#   KEYSTORE/private/{ca,identity_ca,permissions_ca}.key.pem
#   KEYSTORE/enclaves/governance.xml, governance.p7s
#   KEYSTORE/enclaves/<ENCLAVE>/{cert.pem,key.pem,identity_ca.cert.pem,
#       permissions_ca.cert.pem,governance.p7s,permissions.xml,permissions.p7s}
#
# Governance: domains 0–232, no unauthenticated participants, join access control;
# discovery, liveliness and every whole RTPS message encrypted and authenticated with
# the keys of authenticated participants (so a peer without credentials can neither read
# nor inject anything); every topic with read and write access control. Per-topic
# data/metadata protection is NONE: RustDDS 0.15.1 fails to register the crypto of a
# participant's second local endpoint ("CryptoHandle ... already associated with
# receiver-specific encode key materials") and nothing is delivered; whole-message
# (rtps) protection already covers every topic. Permissions: by ROLE (above), on those
# domains. For tests and demos: the CA key is
# unencrypted on disk, and certificates are valid for ten years.
set -euo pipefail
if (($# < 2)); then
  sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
command -v openssl >/dev/null || { echo "sros2-keystore: openssl is missing" >&2; exit 1; }
ks=$1
shift
mkdir -p "$ks/public" "$ks/private" "$ks/enclaves"
days=3650

if [[ ! -f $ks/private/ca.key.pem ]]; then
  openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out "$ks/private/ca.key.pem"
  openssl req -x509 -new -key "$ks/private/ca.key.pem" -sha256 -days $days \
    -subj "/CN=sros2testCA" -out "$ks/public/ca.cert.pem" 2>/dev/null
  for role in identity_ca permissions_ca; do
    ln -sf ca.cert.pem "$ks/public/$role.cert.pem"
    ln -sf ca.key.pem "$ks/private/$role.key.pem"
  done
fi

sign() { # in out
  openssl smime -sign -text -in "$1" -out "$2" -signer "$ks/public/ca.cert.pem" -inkey "$ks/private/ca.key.pem"
}

cat >"$ks/enclaves/governance.xml" <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>NONE</metadata_protection_kind>
          <data_protection_kind>NONE</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML
sign "$ks/enclaves/governance.xml" "$ks/enclaves/governance.p7s"

topics() { # the DDS topic names a role may publish, as <topic> elements
  local t=(ros_discovery_info rt/parameter_events rt/rosout)
  case $1 in
    all) t=('*') ;;
    channel) t+=(rt/v2x/scenario rt/v2x/membership rt/v2x/heartbeat 'rt/v2x/*/downlink' 'rt/v2x/*/rx'
                 rt/v2x/channel/stats rt/v2x/markers rt/clock) ;;
    nodes) t+=(rt/v2x/uplink rt/v2x/heartbeat 'rt/v2x/*/state') ;;
    observer) ;;
    *) echo "sros2-keystore: unknown role $1 (all, channel, nodes, observer)" >&2; exit 2 ;;
  esac
  printf '<topic>%s</topic>' "${t[@]}"
}

for spec in "$@"; do
  enclave=${spec%%=*}
  role=all
  [[ $spec == *=* ]] && role=${spec#*=}
  [[ $enclave == /* ]] || { echo "sros2-keystore: enclave $enclave must start with /" >&2; exit 2; }
  publish=$(topics "$role")
  d="$ks/enclaves${enclave}"
  mkdir -p "$d"
  cn=$enclave
  openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out "$d/key.pem"
  openssl req -new -key "$d/key.pem" -subj "/CN=${cn//\//\\/}" -out "$d/req.pem"
  serial=$(od -An -N8 -tu8 /dev/urandom | tr -d ' ')
  openssl x509 -req -in "$d/req.pem" -CA "$ks/public/ca.cert.pem" -CAkey "$ks/private/ca.key.pem" \
    -set_serial "$serial" -sha256 -days $days -out "$d/cert.pem" 2>/dev/null
  rm -f "$d/req.pem"
  ln -sf "$(realpath --relative-to="$d" "$ks/public/ca.cert.pem")" "$d/identity_ca.cert.pem"
  ln -sf "$(realpath --relative-to="$d" "$ks/public/ca.cert.pem")" "$d/permissions_ca.cert.pem"
  cp "$ks/enclaves/governance.p7s" "$d/governance.p7s"
  not_before=$(date -u +%Y-%m-%dT%H:%M:%S)
  not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
  cat >"$d/permissions.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$cn">
      <subject_name>CN=$cn</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish><topics>$publish</topics></publish>
        <subscribe><topics><topic>*</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  sign "$d/permissions.xml" "$d/permissions.p7s"
  echo "enclave $enclave ($role): $d"
done
